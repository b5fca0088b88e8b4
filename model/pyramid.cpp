#include "model/pyramid.h"

#include "material/layout.h"

#include <algorithm>

#include <cmath>

namespace neumip {

void sampleBilinear(const Texture& t, glm::vec2 uv, float* out) {
    // A non-finite coordinate (an offset from infinite inputs) reads texel 0 instead of indexing
    // out of bounds; the caller's finiteOrZero deals with the value.
    const float x = std::isfinite(uv.x) ? uv.x * t.size - 0.5f : 0.0f;
    const float y = std::isfinite(uv.y) ? uv.y * t.size - 0.5f : 0.0f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    auto wrap = [n = t.size](float i) {
        const int k = int(std::fmod(i, float(n)));
        return k < 0 ? k + n : k;
    };
    const int i0 = wrap(fx), i1 = wrap(fx + 1.0f), j0 = wrap(fy), j1 = wrap(fy + 1.0f);
    for (int c = 0; c < t.channels; ++c) {
        const float bottom = (1 - ax) * t.at(i0, j0, c) + ax * t.at(i1, j0, c);
        const float top = (1 - ax) * t.at(i0, j1, c) + ax * t.at(i1, j1, c);
        out[c] = (1 - ay) * bottom + ay * top;
    }
}

void samplePyramid(const LatentPyramid& p, glm::vec2 uv, float level, float* out) {
    const float l = std::clamp(level, 0.0f, float(p.levelCount() - 1));
    const int s0 = int(std::floor(l));
    const int s1 = std::min(s0 + 1, p.levelCount() - 1);
    const float t = l - float(s0);
    sampleBilinear(p.levels[s0], uv, out);
    if (t == 0.0f) return;
    float upper[layout::kMaxLatentChannels];
    sampleBilinear(p.levels[s1], uv, upper);
    for (int c = 0; c < p.channels; ++c) out[c] = (1 - t) * out[c] + t * upper[c];
}

}  // namespace neumip
