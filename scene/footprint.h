#pragma once
// The one constant that links a pixel of a GL rendering to a pixel of a reference rendering
// (NEUMIP.md §3, docs/conventions.md): the reference renderer filters each pixel with a Gaussian
// of this standard deviation in pixels, and the GL renderer turns the texel footprint ρ of a
// pixel into σ = kPixelFilterSigma · ρ.
#include <algorithm>
#include <cmath>

namespace neumip {

inline constexpr float kPixelFilterSigma = 0.5f;

// Pyramid level of footprint σ (level-0 texels): clamp(log2(σ / σ0), 0, L - 1).
inline float pyramidLevel(float sigma, float baseRadius, int levels) {
    const float l = std::log2(std::max(sigma, 1e-30f) / baseRadius);
    return std::clamp(l, 0.0f, float(levels - 1));
}

}  // namespace neumip
