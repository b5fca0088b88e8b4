#pragma once
// The curriculum's periodic Gaussian blur of a latent texture (the pyramid's levels and T_off),
// differentiable. One operator, four computations of it; the curriculum uses Direct, the others
// are the bench's and the tests' comparisons.
#include <torch/torch.h>

namespace neumip::train {

// Direct: each output row (then column) the weighted sum of the 2h + 1 rows (columns) the kernel
//         reaches, h = ceil(4σ), as vector multiply-adds over whole texel rows; no copies but
//         one periodically padded row per row of the second pass.
// Banded: products by the circulant's band of non-zero diagonals (dense where the band would
//         not be narrower than the texture).
// Dense:  products by the dense circulant.
// Fft:    rfft2, a product by the circulant's real spectrum, irfft2.
enum class BlurMethod { Direct, Banded, Dense, Fft };

// Periodic Gaussian blur of a texel-major [N * N, c] texture, σ in texels: the operator of
// imaging/periodic_blur.h (kernel truncated at 4σ, folded onto the period). Returns a
// contiguous tensor (the texture lookups read it by pointer); σ <= 0 returns the texture.
torch::Tensor periodicBlur(const torch::Tensor& texture, int size, double sigma,
                           BlurMethod method = BlurMethod::Direct);

}  // namespace neumip::train
