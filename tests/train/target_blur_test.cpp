// The trainer's fast level blur gives the numbers of imaging/periodic_blur.
#include <random>

#include <gtest/gtest.h>

#include <torch/torch.h>

#include "imaging/periodic_blur.h"
#include "train/model.h"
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

double largestDifference(const Image& a, const Image& b) {
    double worst = 0;
    for (size_t k = 0; k < a.pixels.size(); ++k) worst = std::max(worst, double(std::abs(a.pixels[k] - b.pixels[k])));
    return worst;
}

Image randomImage(int size, int channels, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 2.0f);
    Image image(size, size, channels);
    for (float& v : image.pixels) v = unit(rng);
    return image;
}

// At 256² the blur of a narrow kernel runs as blocks of a band matrix (train/latent_blur.cpp's
// blurRows) instead of the dense circulant: the same taps, so the same numbers.
TEST(TargetBlur, BandedBlurEqualsPeriodicGaussianBlur) {
    const Image image = randomImage(256, 2, 5);
    // σ 0.866 .. 16: bands of 2h + 1 = 9 .. 129 taps; 40: wider than the period allows, dense.
    for (double sigma : {0.866, 1.0, 2.5, 4.0, 8.0, 16.0, 40.0}) {
        // Float sums over up to 129 taps of weights summing to 1 on values <= 2: each pass rounds
        // by a few ulps of 2 (2.4e-7) at most 129 times, 1e-5 bounds the two passes with margin.
        EXPECT_LT(largestDifference(periodicGaussianBlur(image, sigma), circulantPeriodicBlur(image, sigma)), 1e-5)
            << "sigma " << sigma;
    }
}

// The curriculum's blur as direct sums over the taps, and in the frequency domain: the same
// operator, so the same numbers, for kernels from a third of a texel (the narrowest the pyramid
// curriculum applies) to wider than the period, on every size of a 256² pyramid's levels, with
// channel counts that leave a row a whole number of vectors (7 x 256) or not (3 x 8, 7 x 2).
TEST(TargetBlur, DirectAndFftBlurEqualPeriodicGaussianBlur) {
    for (BlurMethod method : {BlurMethod::Direct, BlurMethod::Fft})
        for (int n : {256, 64, 8, 2})
            for (int c : {7, 3}) {
                const Image image = randomImage(n, c, 7);
                auto t = torch::from_blob(const_cast<float*>(image.pixels.data()), {int64_t(n) * n, c});
                for (double sigma : {0.34, 0.866, 2.5, 8.0, 40.0}) {
                    auto blurred = periodicBlur(t, n, sigma, method);
                    ASSERT_TRUE(blurred.is_contiguous()) << "the texture lookups read the blurred levels by pointer";
                    Image result(n, n, c);
                    std::copy(blurred.data_ptr<float>(), blurred.data_ptr<float>() + blurred.numel(), result.pixels.begin());
                    // Direct: the bound of the banded test above (the same float sums over the
                    // taps). Fft: each of the log2(n²) <= 16 butterfly stages rounds by an ulp of
                    // its running sums (values <= 2), well under 1e-5.
                    EXPECT_LT(largestDifference(periodicGaussianBlur(image, sigma), result), 1e-5)
                        << (method == BlurMethod::Fft ? "fft" : "direct") << ", n " << n << ", c " << c << ", sigma " << sigma;
                }
            }
}

// The blur is differentiated through (the latents' curriculum): with a symmetric kernel its
// adjoint is itself, so the gradient of <blur(x), g> with respect to x is blur(g).
TEST(TargetBlur, BlurGradientIsTheBlurOfTheIncomingGradient) {
    const int n = 256, c = 3;
    const Image g = randomImage(n, c, 6);
    for (BlurMethod method : {BlurMethod::Direct, BlurMethod::Banded, BlurMethod::Fft})
        for (double sigma : {1.0, 8.0}) {
            auto x = torch::rand({n * n, c}).requires_grad_(true);
            auto gt = torch::from_blob(const_cast<float*>(g.pixels.data()), {n * n, c});
            (periodicBlur(x, n, sigma, method) * gt).sum().backward();
            const Image expected = periodicGaussianBlur(g, sigma);
            auto grad = x.grad().contiguous();
            double worst = 0;
            for (int64_t k = 0; k < grad.numel(); ++k)
                worst = std::max(worst, double(std::abs(grad.data_ptr<float>()[k] - expected.pixels[size_t(k)])));
            EXPECT_LT(worst, 1e-5) << "sigma " << sigma << ", method " << int(method);
        }
}

}  // namespace
}  // namespace neumip::train
