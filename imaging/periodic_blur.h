#pragma once
// Periodic (wrap-around) Gaussian blur of one period of a tiling image. For fixed directions the
// multi-resolution BTF at footprint σ is the periodic blur of the σ0 image (docs/conventions.md).
#include <vector>

#include "imaging/image.h"

namespace neumip {

// The Gaussian of standard deviation `sigma` pixels, truncated at 4σ, normalised to sum 1 and
// folded onto the n pixels of one period: weight[k] is the total weight of all pixels congruent
// to offset k modulo n. The blur below and the trainer's periodic blur (train/model.cpp) use it.
std::vector<double> periodicGaussianKernel(double sigma, int n);

// Separable blur, standard deviation `sigma` in pixels, kernel truncated at 4σ and wrapped
// around the period as often as needed (a kernel wider than the image wraps several times).
// sigma <= 0 returns the image unchanged.
Image periodicGaussianBlur(const Image& image, double sigma);

// Standard deviation that blurs a σ0-filtered image to footprint σ: sqrt(σ² - σ0²).
double extraBlurSigma(double sigma, double sigma0);

}  // namespace neumip
