#pragma once
// The numeric guards of the NeuMIP formulas, one named function each. glsl/guards.glsl holds the
// same functions with the same constants; docs/conventions.md says why each bound is what it is.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "material/layout.h"

namespace neumip {

// exp that cannot overflow (layout::kMaxLogRadiance says why the bound is what it is).
inline float boundedExp(float x) { return std::exp(std::min(x, layout::kMaxLogRadiance)); }

// The denominator of the fixed function H: u' = u + r (ωo.x, ωo.y) / max(ωo.z, min_cos).
inline float offsetCosine(float cosTheta, float minCos) { return std::max(cosTheta, minCos); }

inline float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }

// normalize(ωi + ωo); the normal when they cancel (never for two directions above the surface).
inline glm::vec3 halfVector(glm::vec3 wi, glm::vec3 wo) {
    const glm::vec3 h = wi + wo;
    const float l = glm::length(h);
    return l > 1e-8f ? h / l : glm::vec3(0.0f, 0.0f, 1.0f);
}

inline glm::vec3 finiteOrZero(glm::vec3 c) {
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(c[k])) c[k] = 0.0f;
    return c;
}

}  // namespace neumip
