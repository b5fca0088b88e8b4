// SSIM and PSNR on images whose values are known in closed form.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "imaging/metrics.h"
#include "report/error_measures.h"
#include "report/ssim.h"

using namespace neumip;

namespace {

Image constant(int size, float value) { return Image(size, size, 3, value); }

Image noise(int size, float mean, float amplitude, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-amplitude, amplitude);
    Image img(size, size, 3);
    for (float& p : img.pixels) p = mean + u(rng);
    return img;
}

}  // namespace

TEST(Ssim, IdenticalImagesScoreOne) {
    const Image a = noise(32, 0.5f, 0.4f, 1);
    // Every window gives (2μ² + C1)(2σ² + C2) / ((2μ² + C1)(2σ² + C2)) = 1 up to rounding of the sums.
    EXPECT_NEAR(ssim(a, a), 1.0, 1e-12);
}

TEST(Ssim, ConstantImagesFollowTheLuminanceTerm) {
    // Flat images have no variance: SSIM = (2ab + C1) / (a² + b² + C1) with C1 = 1e-4, C2 cancels.
    const double a = 0.2, b = 0.6, c1 = 1e-4;
    const double expected = (2 * a * b + c1) / (a * a + b * b + c1);
    // float images of 0.2 and 0.6 hold those values to ~1e-8; the window sums add ~1e-15.
    EXPECT_NEAR(ssim(constant(16, float(a)), constant(16, float(b))), expected, 1e-6);
}

TEST(Ssim, IsSymmetricAndFallsWithNoise) {
    const Image clean = constant(48, 0.5f);
    const Image weak = noise(48, 0.5f, 0.05f, 2), strong = noise(48, 0.5f, 0.3f, 2);
    EXPECT_NEAR(ssim(clean, weak), ssim(weak, clean), 1e-12);  // the formula is symmetric in a and b
    EXPECT_LT(ssim(clean, strong), ssim(clean, weak));
    EXPECT_LT(ssim(clean, weak), 1.0);
}

TEST(Ssim, SeesStructureThatPsnrDoesNot) {
    // A brightness shift and a noise of the same mean squared error: PSNR cannot tell them
    // apart, SSIM must rate the shift (structure kept) above the noise (structure lost).
    const Image base = noise(64, 0.5f, 0.2f, 3);
    Image shifted = base, noisy = base;
    const float d = 0.05f;
    std::mt19937 rng(4);
    for (float& p : shifted.pixels) p += d;
    for (float& p : noisy.pixels) p += (rng() & 1) ? d : -d;
    EXPECT_NEAR(psnr(base, shifted), psnr(base, noisy), 1e-3);  // both MSE = d²
    EXPECT_GT(ssim(base, shifted), ssim(base, noisy));
}

TEST(Ssim, RejectsMismatchedImages) {
    EXPECT_THROW(ssim(constant(16, 0.f), constant(17, 0.f)), std::invalid_argument);
    EXPECT_THROW(ssim(constant(8, 0.f), constant(8, 0.f)), std::invalid_argument);  // smaller than the window
}

TEST(ErrorMeasures, PsnrOfAKnownOffset) {
    // Every channel off by 0.1: MSE = 0.01, PSNR = 10 log10(1 / 0.01) = 20 dB exactly (in float: 0.1f).
    const ErrorMeasures e = measureError(constant(16, 0.3f), constant(16, 0.2f), 0.0f);
    const double d = double(0.3f) - double(0.2f);
    EXPECT_NEAR(e.psnrLinear, -10.0 * std::log10(d * d), 1e-4);
    EXPECT_GT(e.psnrSrgb, 0.0);
    EXPECT_LT(e.ssim, 1.0);
}
