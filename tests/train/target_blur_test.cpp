// The trainer's fast level blur gives the numbers of imaging/periodic_blur.
#include <random>

#include <gtest/gtest.h>

#include "imaging/periodic_blur.h"
#include "train/target_blur.h"

namespace neumip::train {
namespace {

TEST(TargetBlur, EqualsPeriodicGaussianBlur) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> unit(0.0f, 2.0f);
    Image image(32, 32, 3);
    for (float& v : image.pixels) v = unit(rng);
    // The σ of levels 1..7 over σ0 = 0.5 (sqrt(σ_s² - σ0²)), and kernels wider than the period.
    for (double sigma : {0.866, 1.936, 3.969, 15.99, 63.998}) {
        const Image a = periodicGaussianBlur(image, sigma), b = circulantPeriodicBlur(image, sigma);
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        double worst = 0;
        for (size_t k = 0; k < a.pixels.size(); ++k) worst = std::max(worst, double(std::abs(a.pixels[k] - b.pixels[k])));
        // imaging sums in double, BLAS in float over 32 taps of values <= 2: a few float ulps.
        EXPECT_LT(worst, 2e-6) << "sigma " << sigma;
    }
    const Image same = circulantPeriodicBlur(image, 0.0);
    EXPECT_EQ(same.pixels, image.pixels);
}

}  // namespace
}  // namespace neumip::train
