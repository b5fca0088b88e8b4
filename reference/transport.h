#pragma once
// Light transport inside the mesostructure: a path tracer with next-event estimation toward a
// directional light of unit irradiance (NEUMIP.md §1), hard shadows, and a fixed number of
// indirect bounces. The estimate is M, i.e. π times the radiance per unit irradiance
// (docs/conventions.md, "Radiance unit"), so a flat white Lambert surface gives cosθi.
#include <cstdint>

#include "reference/periodic_scene.h"
#include "reference/random.h"

namespace neumip::reference {

struct RayCounter {
    uint64_t rays = 0;
};

// One path from `origin` along `direction` (unit). `wi`: unit direction to the light.
// bounces = 0: direct light only; each further bounce adds one scattering event before the
// light is connected.
glm::vec3 tracePath(const PeriodicScene& scene, const MaterialSource& source, glm::vec3 origin, glm::vec3 direction,
                    const glm::vec3& wi, int bounces, Random& random, RayCounter& counter);

}  // namespace neumip::reference
