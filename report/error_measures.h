#pragma once
// The three error measures of the report for one rendered image against its reference:
// PSNR on linear radiance (peak 1: a lit white diffuse patch, docs/conventions.md "Radiance
// unit"), PSNR on tone-mapped sRGB values and SSIM on the same tone-mapped values.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "imaging/image.h"

namespace neumip {

struct ErrorMeasures {
    double psnrLinear = 0.0;  // dB
    double psnrSrgb = 0.0;    // dB, after toneMap(·, exposure)
    double ssim = 0.0;        // tone-mapped sRGB, 1 = identical
};

ErrorMeasures measureError(const Image& rendered, const Image& reference, float exposureStops);

// A mesh shot that does not fill the frame (the sphere views): the measures over the pixels that
// both images cover fully. The GL render's alpha is 1 on the mesh and 0 elsewhere; the
// reference's is the fraction of its pixel filter's samples that meet the mesh. A pixel is
// compared when both alphas are at least kFullCoverage (i.e. 1: every reference sample hit).
inline constexpr float kFullCoverage = 1.0f - 1e-6f;

// 1 where both images have alpha ≥ kFullCoverage (both need 4 channels and the same size).
std::vector<uint8_t> fullCoverageMask(const Image& a, const Image& b);

struct MaskedErrorMeasures {
    ErrorMeasures error;       // PSNR over the masked pixels; SSIM over the windows inside the mask
    size_t pixels = 0;         // pixels compared
    size_t ssimWindows = 0;    // 11 x 11 windows that lie wholly inside the mask
};
// NaN measures when no pixel (no window, for SSIM) is left.
MaskedErrorMeasures measureMaskedError(const Image& rendered, const Image& reference, float exposureStops);

}  // namespace neumip
