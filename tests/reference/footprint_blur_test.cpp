// For fixed directions, M at footprint σ is the periodic Gaussian blur of the σ0 image by
// sqrt(σ² - σ0²) (docs/conventions.md, "Dataset levels"): check against rendering with the wide
// footprint directly, at two σ.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "imaging/periodic_blur.h"
#include "reference/footprint_image.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

double rmsDifference(const Image& a, const Image& b) {
    double sum = 0.0;
    for (size_t k = 0; k < a.pixels.size(); ++k) sum += double(a.pixels[k] - b.pixels[k]) * (a.pixels[k] - b.pixels[k]);
    return std::sqrt(sum / a.pixels.size());
}

TEST(FootprintBlur, PeriodicBlurOfSigma0ImageEqualsWideFootprint) {
    const auto dir = testing::temporaryFolder("blur");
    // Structure at wavelengths of 16 and 8 texels of the 32² image, so blurs of 1.5 and 3 texels
    // change it visibly; a box at the period's corner makes any non-periodic blur show.
    const auto height = testing::writeHeightImage(dir / "h.exr", 64, [](float u, float v) {
        const bool box = u < 0.2f && v < 0.2f;
        return box ? 1.0f : 0.4f + 0.25f * std::sin(2 * kPi * 2 * u) * std::sin(2 * kPi * 4 * v);
    });
    const nlohmann::json object = {{"kind", "heightfield"}, {"height", "h.exr"}, {"height_scale", 0.1}, {"albedo", 1.0}};
    const MaterialSource source = parseSource(object, dir, "test");
    const PeriodicScene scene(source, 2);
    const glm::vec3 wi = glm::normalize(glm::vec3(0.5f, 0.3f, 0.8f)), wo = glm::normalize(glm::vec3(-0.3f, 0.2f, 0.9f));
    FootprintSettings s;
    s.resolution = 32;
    s.bounces = 0;
    s.threads = 2;
    auto render = [&](double sigma, int spp, uint64_t key) {
        s.sigma = sigma;
        s.spp = spp;
        s.key = key;
        return renderFootprintImage(scene, source, wi, wo, s);
    };
    constexpr double kSigma0 = 0.5;
    const Image base = render(kSigma0, 256, 1), baseAgain = render(kSigma0, 256, 2);
    // Per-pixel Monte Carlo noise of an image is rms(two independent renders) / sqrt(2).
    const double baseNoise = rmsDifference(base, baseAgain) / std::sqrt(2.0);
    for (double sigma : {1.5, 3.0}) {
        const Image wide = render(sigma, 1024, 3), wideAgain = render(sigma, 1024, 4);
        const double wideNoise = rmsDifference(wide, wideAgain) / std::sqrt(2.0);
        const Image blurred = periodicGaussianBlur(base, extraBlurSigma(sigma, kSigma0));
        // The difference of two independent unbiased estimates has rms sqrt(σ_wide² + σ_blurred²)
        // with σ_blurred <= σ_base (a blur averages noise down). Over 3072 values the rms is
        // known to ~2 %, so 1.2 x that bound leaves a 10σ margin and no room for a systematic
        // error of the size of the noise.
        const double bound = 1.2 * std::sqrt(wideNoise * wideNoise + baseNoise * baseNoise);
        EXPECT_LT(rmsDifference(blurred, wide), bound) << "σ " << sigma;
        // Control: the unblurred image is far from the wide footprint, so the test can fail.
        EXPECT_GT(rmsDifference(base, wide), 5 * bound) << "σ " << sigma;
    }
}

}  // namespace
}  // namespace neumip::reference
