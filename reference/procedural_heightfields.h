#pragma once
// Procedural heightfield materials: `cliff` (terraced fractal rock with albedo variation) and
// `specular` (smooth bumps of low-roughness metal, a high dynamic range highlight).
#include <cstdint>

#include "reference/heightfield.h"

namespace neumip::reference {

struct ProceduralHeightfield {
    Heightfield field;
    SurfaceMaterial material;
};

ProceduralHeightfield makeCliff(int resolution, uint64_t seed);
ProceduralHeightfield makeSpecularBumps(int resolution, uint64_t seed, float roughness, glm::vec3 f0);

}  // namespace neumip::reference
