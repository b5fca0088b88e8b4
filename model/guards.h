#pragma once
// The numeric guards of the NeuMIP formulas, one named function each. glsl/guards.glsl holds the
// same functions with the same constants; docs/conventions.md says why each bound is what it is.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace neumip {

inline constexpr float kMaxLogRadiance = 20.0f;

// exp that cannot overflow: e^20 ≈ 4.9e8 stays finite after any light intensity the tools accept.
inline float boundedExp(float x) { return std::exp(std::min(x, kMaxLogRadiance)); }

// The denominator of the fixed function H: u' = u + r (ωo.x, ωo.y) / max(ωo.z, min_cos).
inline float offsetCosine(float cosTheta, float minCos) { return std::max(cosTheta, minCos); }

inline float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }

inline glm::vec3 finiteOrZero(glm::vec3 c) {
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(c[k])) c[k] = 0.0f;
    return c;
}

}  // namespace neumip
