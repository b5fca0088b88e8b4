#pragma once
// Standard normal variates from uniform points, two ways (docs/reference.md, "Randomness"):
// Box-Muller for the independent sampler (its original stream), the inverse CDF per axis for
// the low-discrepancy sampler, where an axis-aligned stratum of [0, 1)² stays an axis-aligned
// rectangle of the plane, so the points' stratification survives the warp.
#include <glm/glm.hpp>

namespace neumip::reference {

// Standard normal quantile Φ⁻¹(p) for p in (0, 1), about 1e-15 relative.
double normalQuantile(double p);

// Standard normal pair by Box-Muller from a point of [0, 1)².
glm::vec2 gaussianPair(const glm::dvec2& xi);

// Standard normal pair (Φ⁻¹(x), Φ⁻¹(y)) from a point of [0, 1)²; 0 is moved in by half of the
// sampler's 2^-32 resolution so the quantile stays finite.
glm::vec2 gaussianPairByQuantile(const glm::dvec2& xi);

}  // namespace neumip::reference
