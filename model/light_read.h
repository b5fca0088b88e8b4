#pragma once
// The light read (docs/conventions.md, "The light read"): where the decoder's second pyramid
// lookup lands, on the shadow ray of the visible point.
#include <glm/glm.hpp>

#include "model/guards.h"

namespace neumip {

// u_L = u' - scale r (ωi.x, ωi.y) / max(ωi.z, minCos); r = 0 (no offset) reads at u' itself.
inline glm::vec2 lightReadUv(float scale, float minCos, glm::vec2 lookup, float depth, glm::vec3 wi) {
    return lookup - scale * depth * glm::vec2(wi.x, wi.y) / offsetCosine(wi.z, minCos);
}

}  // namespace neumip
