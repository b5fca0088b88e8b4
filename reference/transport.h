#pragma once
// Light transport inside the mesostructure: a path tracer with next-event estimation toward a
// directional light of unit irradiance (NEUMIP.md §1), hard shadows, and a fixed number of
// indirect bounces. The estimate is M, i.e. π times the radiance per unit irradiance
// (docs/conventions.md, "Radiance unit"), so a flat white Lambert surface gives cosθi.
#include <cstdint>

#include "reference/periodic_scene.h"
#include "reference/sampler.h"

namespace neumip::reference {

// Secondary rays start this far off the surface along its normal: far above float rounding of
// coordinates of order 1, far below the finest feature (a texel of a 4096² height image).
inline constexpr float kRayOffset = 1e-5f;

struct RayCounter {
    uint64_t rays = 0;
};

// The light, in the local frame of the patch (texture space, periods). Directional: unit
// irradiance times `intensity` on a surface facing it. Point: radiant intensity `intensity`,
// irradiance intensity / d² with d in world units (d_world = d_periods / periodsPerUnit).
struct PatchLight {
    enum class Type { Directional, Point } type = Type::Directional;
    glm::vec3 direction{0.0f, 0.0f, 1.0f};  // directional: unit, toward the light
    glm::vec3 position{0.0f};               // point: local position, periods
    float intensity = 1.0f;
    float periodsPerUnit = 1.0f;

    static PatchLight directional(const glm::vec3& wi) { PatchLight l; l.direction = wi; return l; }
    // Direction toward the light from p, its distance (periods) and the irradiance it delivers
    // to a surface facing it. A light below the macro surface (direction.z <= 0) delivers none:
    // M = 0 there (NEUMIP.md §1).
    bool toward(const glm::vec3& p, glm::vec3& wi, float& distance, float& irradiance) const;
};

// One path from `origin` along `direction` (unit). bounces = 0: direct light only; each
// further bounce adds one scattering event before the light is connected, its BRDF sample drawn
// from `sampler` (the next dimensions of the current sample; next-event estimation toward the
// light draws none).
glm::vec3 tracePath(const PeriodicScene& scene, const MaterialSource& source, glm::vec3 origin, glm::vec3 direction,
                    const PatchLight& light, int bounces, PixelSampler& sampler, RayCounter& counter);

}  // namespace neumip::reference
