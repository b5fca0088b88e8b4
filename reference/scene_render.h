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

}  // namespace neumip::reference
