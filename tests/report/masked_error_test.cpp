// The sphere views' masked error (report/error_measures.h, measureMaskedError): only pixels that
// both alphas put wholly on the mesh are compared; the others, whatever their colour, are left out.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "report/error_measures.h"
#include "report/ssim.h"

using namespace neumip;

namespace {

constexpr int kSize = 40;

// RGBA noise around 0.5 with alpha 1 inside the square [lo, hi)², `outside` alpha elsewhere.
Image disk(unsigned seed, int lo, int hi, float outside = 0.0f) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.1f, 0.9f);
    Image img(kSize, kSize, 4);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            for (int c = 0; c < 3; ++c) img.at(x, y, c) = u(rng);
            img.at(x, y, 3) = (x >= lo && x < hi && y >= lo && y < hi) ? 1.0f : outside;
        }
    return img;
}

// Copies the colour of `from` into `to` where `to`'s alpha is 1.
void copyCovered(const Image& from, Image& to) {
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (to.at(x, y, 3) >= 1.0f)
                for (int c = 0; c < 3; ++c) to.at(x, y, c) = from.at(x, y, c);
}

}  // namespace

TEST(MaskedError, PixelsOffTheSphereInEitherAlphaAreLeftOut) {
    // The GL render covers [5, 35)², the reference [8, 32)² fully and the rest of [5, 35)² only in
    // part (alpha 0.75, the pixel filter's samples half off the disk). Their colours agree only on
    // [8, 32)²; everywhere else they are independent noise.
    const Image gl = disk(1, 5, 35);
    Image reference = disk(2, 8, 32, 0.0f);
    for (int y = 5; y < 35; ++y)
        for (int x = 5; x < 35; ++x)
            if (reference.at(x, y, 3) < 1.0f) reference.at(x, y, 3) = 0.75f;
    copyCovered(gl, reference);

    const std::vector<uint8_t> mask = fullCoverageMask(gl, reference);
    size_t inMask = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const bool expected = x >= 8 && x < 32 && y >= 8 && y < 32;
            EXPECT_EQ(bool(mask[size_t(y) * kSize + x]), expected) << x << ", " << y;
            inMask += expected;
        }

    const MaskedErrorMeasures e = measureMaskedError(gl, reference, 0.0f);
    EXPECT_EQ(e.pixels, inMask);
    EXPECT_EQ(e.pixels, 24u * 24u);
    EXPECT_TRUE(std::isinf(e.error.psnrLinear) && e.error.psnrLinear > 0);  // identical where compared
    EXPECT_TRUE(std::isinf(e.error.psnrSrgb) && e.error.psnrSrgb > 0);
    EXPECT_EQ(e.ssimWindows, size_t(24 - 10) * (24 - 10));  // 11 x 11 windows wholly inside [8, 32)²
    EXPECT_NEAR(e.error.ssim, 1.0, 1e-9);
    // Unmasked, the same pair is far apart.
    EXPECT_LT(measureError(gl, reference, 0.0f).psnrLinear, 20.0);
}

TEST(MaskedError, PsnrIsThatOfTheComparedPixelsAlone) {
    // A difference of 0.1 on the compared pixels, of 0.5 off them: PSNR = -20 log10(0.1) = 20 dB.
    Image a = disk(3, 10, 30), b = a;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            for (int c = 0; c < 3; ++c) b.at(x, y, c) = a.at(x, y, c) + (a.at(x, y, 3) >= 1.0f ? 0.1f : 0.5f);
    const MaskedErrorMeasures e = measureMaskedError(a, b, 0.0f);
    EXPECT_EQ(e.pixels, 400u);
    EXPECT_NEAR(e.error.psnrLinear, 20.0, 1e-4);
}

TEST(MaskedError, NothingCoveredGivesNaN) {
    const Image a = disk(4, 0, 0), b = disk(5, 0, 40);
    const MaskedErrorMeasures e = measureMaskedError(a, b, 0.0f);
    EXPECT_EQ(e.pixels, 0u);
    EXPECT_EQ(e.ssimWindows, 0u);
    EXPECT_TRUE(std::isnan(e.error.psnrLinear));
    EXPECT_TRUE(std::isnan(e.error.psnrSrgb));
    EXPECT_TRUE(std::isnan(e.error.ssim));
}

TEST(MaskedError, FullMaskIsThePlainSsim) {
    const Image a = disk(6, 0, 40), b = disk(7, 0, 40);
    const std::vector<uint8_t> all(size_t(kSize) * kSize, 1);
    const MaskedSsim s = ssimMasked(a, b, all);
    EXPECT_EQ(s.windows, size_t(kSize - 10) * (kSize - 10));
    EXPECT_NEAR(s.value, ssim(a, b), 1e-12);
}
