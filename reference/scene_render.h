#pragma once
// `neumip-reference render`: scene scripts (docs/scene-format.md) rendered by tracing the real
// mesostructure under the plane mesh (docs/reference.md, "Reference renders"). Only the
// `plane` mesh and isotropic uv_scale are supported; `flat` mode renders the σ-filtered
// texture-space image of the source like a dataset image.
#include <cstdint>
#include <filesystem>

#include "imaging/image.h"
#include "reference/periodic_scene.h"
#include "reference/sampler.h"
#include "reference/transport.h"
#include "scene/scene.h"

namespace neumip::reference {

struct RenderOptions {
    std::filesystem::path scene;
    std::filesystem::path out;
    int spp = 64;
    int bounces = 1;
    int threads = 1;
    uint64_t seed = 1;
    SamplerKind sampler = SamplerKind::Sobol;
    bool progress = true;
};

// The material source a scene's `material` names: a source .json, or a trained folder (or its
// material.json) whose `training.source` is resolved against the folder, then each of its
// ancestors in turn (datasets record it relative to the repository root).
std::filesystem::path resolveSourcePath(const std::filesystem::path& material);

// One shot as a linear RGBA image (alpha: fraction of the pixel filter's samples on the mesh).
Image renderShot(const Shot& shot, const PeriodicScene& scene, const MaterialSource& source, const RenderOptions& options,
                 uint64_t shotKey);

void renderScene(const RenderOptions& options);

// The `sphere` mesh: where the world ray origin + t·direction (direction unit) first meets the
// unit sphere. False if it misses; else the path's start on the patch's top plane (the texture
// coordinate uv · uvScale + uvOffset of the sphere's own uv, reduced to one period), the ray's
// direction in the sphere's tangent frame there, and the light seen from that point.
bool enterUnitSphere(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec2& uvScale, const glm::dvec2& uvOffset,
                     const Light& light, glm::vec3& localOrigin, glm::vec3& localDirection, PatchLight& patchLight);

}  // namespace neumip::reference
