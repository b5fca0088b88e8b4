#pragma once
// imaging/periodic_blur's periodic Gaussian (same kernel: truncated at 4σ, folded onto the
// period, normalised) applied as two products with its circulant matrix through BLAS: the same
// numbers (test: train_tests TargetBlur.*) about 50x faster for the wide kernels of the coarse
// levels, which take minutes per dataset otherwise.
#include "imaging/image.h"

namespace neumip::train {

// Square images only (one period of a texture). sigma <= 0 returns the image unchanged.
Image circulantPeriodicBlur(const Image& image, double sigma);

}  // namespace neumip::train
