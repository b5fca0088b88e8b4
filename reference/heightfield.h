#pragma once
// A heightfield over one period and its triangle mesh. Heights are the values of the height
// image: 1 on the top plane z = 0, 0 at z = -H.
#include <vector>

#include "reference/source.h"

namespace neumip::reference {

struct Heightfield {
    int size = 0;                // N x N samples per period, v-up rows
    std::vector<float> heights;  // in [0, 1]
    float at(int i, int j) const;  // wraps i, j into [0, N)
};

// One vertex per texel centre ((i + 0.5)/N, (j + 0.5)/N, (h - 1) H), plus one ring of wrapped
// vertices around the period, so the mesh covers [-0.5/N, 1 + 0.5/N]² and a ray that crosses the
// period's edge always meets a triangle on one side or the other.
TriangleMesh heightfieldMesh(const Heightfield& field, float depth, int material);

}  // namespace neumip::reference
