#include "imaging/tonemap.h"

#include <algorithm>
#include <cmath>

namespace neumip {

float linearToSrgb(float linear) {
    const float x = std::isfinite(linear) ? std::clamp(linear, 0.0f, 1.0f) : 0.0f;
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

Image toneMap(const Image& linear, float exposureStops) {
    Image out = linear;
    const float scale = std::exp2(exposureStops);
    const int colour = std::min(linear.channels, 3);
    for (size_t p = 0; p < size_t(linear.width) * linear.height; ++p)
        for (int c = 0; c < colour; ++c)
            out.pixels[p * linear.channels + c] = linearToSrgb(linear.pixels[p * linear.channels + c] * scale);
    return out;
}

}  // namespace neumip
