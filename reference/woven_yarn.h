#pragma once
// Plain-weave fabric of one period: two warp yarns along v (at u = 1/4, 3/4) and two weft
// yarns along u (at v = 1/4, 3/4), each passing alternately over and under the yarns it crosses,
// above a dark backing plane at z = -H. Yarns are swept tubes, triangulated.
#include "reference/source.h"

namespace neumip::reference {

struct WeaveOptions {
    bool twisted = false;      // false: one straight yarn of elliptic section; true: plies
    int plies = 3;             // twisted: plies per yarn
    int twist = 3;             // twisted: turns of the plies per period (integer, so it tiles)
    glm::vec3 warpAlbedo{0.62f, 0.12f, 0.10f};
    glm::vec3 weftAlbedo{0.85f, 0.80f, 0.68f};
    glm::vec3 backingAlbedo{0.05f};
};

// Fills depth, materials and meshes of `source`.
void makeWeave(const WeaveOptions& options, MaterialSource& source);

}  // namespace neumip::reference
