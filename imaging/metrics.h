#pragma once
// Image error measures shared by the tests, the trainer and the report.
#include "imaging/image.h"

namespace neumip {

double meanSquaredError(const Image& a, const Image& b, int channels = 3);
// PSNR in dB with the given peak (1 for linear radiance and for display-referred values).
double psnr(const Image& a, const Image& b, double peak = 1.0, int channels = 3);
double maxAbsDifference(const Image& a, const Image& b, int channels = 3);

}  // namespace neumip
