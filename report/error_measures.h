#pragma once
// The three error measures of the report for one rendered image against its reference:
// PSNR on linear radiance (peak 1: a lit white diffuse patch, docs/conventions.md "Radiance
// unit"), PSNR on tone-mapped sRGB values and SSIM on the same tone-mapped values.
#include "imaging/image.h"

namespace neumip {

struct ErrorMeasures {
    double psnrLinear = 0.0;  // dB
    double psnrSrgb = 0.0;    // dB, after toneMap(·, exposure)
    double ssim = 0.0;        // tone-mapped sRGB, 1 = identical
};

ErrorMeasures measureError(const Image& rendered, const Image& reference, float exposureStops);

}  // namespace neumip
