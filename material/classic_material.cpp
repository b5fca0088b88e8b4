#include "material/classic_material.h"

#include <cmath>

#include <fmt/format.h>

namespace neumip {

void validateClassicMaterial(const ClassicMaterial& m, const std::string& where) {
    auto fail = [&](const std::string& message) { throw MaterialError(where + ": " + message); };
    if (!(m.depth > 0.0f) || !std::isfinite(m.depth)) fail(fmt::format("depth must be finite and > 0, got {}", m.depth));
    if (!(m.baseRadius > 0.0f) || !std::isfinite(m.baseRadius)) fail("base radius must be finite and > 0");
    if (m.maps.channels != kClassicChannels) fail(fmt::format("maps need {} channels, got {}", int(kClassicChannels), m.maps.channels));
    if (m.maps.levels.empty() || m.maps.resolution <= 0) fail("maps have no levels");
    for (int s = 0; s < m.maps.levelCount(); ++s) {
        const Texture& t = m.maps.levels[s];
        if (t.size != std::max(m.maps.resolution >> s, 1) || t.channels != kClassicChannels ||
            t.texels.size() != size_t(t.size) * t.size * t.channels)
            fail(fmt::format("maps level {} has the wrong shape", s));
        for (size_t k = 0; k < t.texels.size(); ++k) {
            const float v = t.texels[k];
            const int c = int(k % kClassicChannels);
            const bool signedChannel = c == kClassicNormal || c == kClassicNormal + 1;
            if (!std::isfinite(v) || v > 1.0f || v < (signedChannel ? -1.0f : 0.0f))
                fail(fmt::format("maps level {} channel {} holds {} (outside its range)", s, c, v));
        }
    }
}

}  // namespace neumip
