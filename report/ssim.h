#pragma once
// Structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004) of two display-referred images:
// local means, variances and covariance under an 11 x 11 Gaussian window of standard deviation
// 1.5 pixels, SSIM = (2 μa μb + C1)(2 σab + C2) / ((μa² + μb² + C1)(σa² + σb² + C2)) with
// C1 = (0.01 L)², C2 = (0.03 L)², L = 1 (the dynamic range of tone-mapped values). The image
// value is the mean over the windows that lie inside the image and over the colour channels.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "imaging/image.h"

namespace neumip {

inline constexpr int kSsimRadius = 5;            // 11 x 11 window
inline constexpr double kSsimWindowSigma = 1.5;  // pixels

double ssim(const Image& a, const Image& b, int channels = 3);

// SSIM over a part of the image: the mean over the windows whose every pixel has a nonzero
// `mask` entry (width x height, row-major, top row first), so pixels outside the mask enter no
// window. Also returns how many windows that were (0: NaN).
struct MaskedSsim {
    double value = 0.0;
    size_t windows = 0;
};
MaskedSsim ssimMasked(const Image& a, const Image& b, const std::vector<uint8_t>& mask, int channels = 3);

}  // namespace neumip
