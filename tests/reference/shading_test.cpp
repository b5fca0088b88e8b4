// The radiance unit and energy: a flat white Lambert patch gives exactly cos θi; nothing
// reflects more than it receives.
#include <cmath>

#include <gtest/gtest.h>

#include "reference/dataset.h"
#include "reference/footprint_image.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

using testing::temporaryFolder;
using testing::whiteLambertHeightfield;
using testing::writeHeightImage;

TEST(Shading, FlatWhiteLambertIsCosThetaIForEveryView) {
    const auto dir = temporaryFolder("flat");
    // A constant height of 0.5 puts the plane at z = -H/2 below the top plane, so every
    // primary ray travels through the slab before it hits.
    const MaterialSource source = whiteLambertHeightfield(writeHeightImage(dir / "h.exr", 8, [](float, float) { return 0.5f; }), 0.1f);
    const PeriodicScene scene(source, 1);
    FootprintSettings s;
    s.resolution = 8;
    s.spp = 4;
    s.bounces = 3;  // indirect rays leave the flat plane and escape: no extra light
    const auto pairs = datasetDirections(7, 20, 0, 0.95);
    for (const auto& p : pairs) {
        const Image image = renderFootprintImage(scene, source, p.wi, p.wo, s);
        for (float value : image.pixels)
            // Every sample gives exactly π · (1/π) · cosθi, so only float rounding of the frame
            // and of the product can differ: a few ulps of values near 1.
            EXPECT_NEAR(value, p.wi.z, 1e-6f);
    }
}

TEST(Shading, BrdfReflectsAtMostTheIncidentEnergy) {
    // Directional albedo ∫ f cosθi dωi by importance sampling (the estimator's weight is
    // f cos / pdf): at most 1 for every view, for the Lambert and the GGX lobe and mixtures.
    const BrdfParameters cases[] = {
        {glm::vec3(1.0f), 0.0f, glm::vec3(0.04f), 0.5f},
        {glm::vec3(1.0f), 1.0f, glm::vec3(1.0f), 0.05f},
        {glm::vec3(1.0f), 1.0f, glm::vec3(1.0f), 1.0f},
        {glm::vec3(1.0f), 0.5f, glm::vec3(1.0f), 0.3f},
    };
    for (const BrdfParameters& p : cases)
        for (float cosO : {1.0f, 0.7f, 0.3f, 0.05f}) {
            const glm::vec3 wo(std::sqrt(1.0f - cosO * cosO), 0.0f, cosO);
            Random random(42);
            constexpr int kSamples = 200000;
            double sum = 0.0, sumSquares = 0.0;
            for (int k = 0; k < kSamples; ++k) {
                const BrdfSample s = sampleBrdf(p, wo, random.uniform(), random.uniform(), random.uniform());
                sum += s.weight.x;
                sumSquares += double(s.weight.x) * s.weight.x;
            }
            const double mean = sum / kSamples;
            const double standardError = std::sqrt(std::max(0.0, sumSquares / kSamples - mean * mean) / kSamples);
            // 4 standard errors: a false failure has probability < 1e-4 per case.
            EXPECT_LE(mean, 1.0 + 4.0 * standardError) << "ks " << p.specular << " α " << p.roughness << " cosθo " << cosO;
            if (p.specular == 0.0f) {
                EXPECT_NEAR(mean, 1.0, 1e-5);  // cosine sampling is exact for Lambert
            }
        }
}

TEST(Shading, BumpyPatchReflectsAtMostTheIrradiance) {
    // Outgoing flux per unit macro area is (1/π) ∫ M cosθo dωo, the mean of M over ωo uniform
    // on the full projected disk; it must not exceed the irradiance cosθi.
    const auto dir = temporaryFolder("bumpy");
    const auto height = writeHeightImage(dir / "h.exr", 32, [](float u, float v) {
        return 0.5f + 0.25f * std::sin(2.0f * float(M_PI) * u) * std::cos(4.0f * float(M_PI) * v);
    });
    const nlohmann::json object = {{"kind", "heightfield"}, {"height", "h.exr"}, {"height_scale", 0.2},
                                   {"albedo", 1.0}, {"brdf", {{"specular", 0.5}, {"f0", 1.0}, {"roughness", 0.3}}}};
    const MaterialSource source = parseSource(object, dir, "test");
    const PeriodicScene scene(source, 1);
    FootprintSettings s;
    s.resolution = 16;
    s.spp = 4;
    s.bounces = 4;
    for (float cosI : {1.0f, 0.5f}) {
        const glm::vec3 wi(std::sqrt(1.0f - cosI * cosI), 0.0f, cosI);
        double sum = 0.0, sumSquares = 0.0;
        constexpr int kViews = 400;
        Random random(3);
        for (int k = 0; k < kViews; ++k) {
            const glm::vec3 wo = sampleProjectedDisk(random.uniformDouble(), random.uniformDouble(), 1.0);
            if (wo.z <= 1e-3f) continue;
            s.key = uint64_t(k);
            const Image image = renderFootprintImage(scene, source, wi, wo, s);
            double mean = 0.0;
            for (size_t i = 0; i < image.pixels.size(); i += 3) mean += image.pixels[i];
            mean /= image.width * image.height;
            sum += mean;
            sumSquares += mean * mean;
        }
        const double mean = sum / kViews;
        const double standardError = std::sqrt(std::max(0.0, sumSquares / kViews - mean * mean) / kViews);
        // 4 standard errors of the estimate over views: false failures < 1e-4.
        EXPECT_LE(mean, cosI + 4.0 * standardError) << "cosθi " << cosI;
        EXPECT_GT(mean, 0.5 * cosI);  // and it is not trivially dark
    }
}

}  // namespace
}  // namespace neumip::reference
