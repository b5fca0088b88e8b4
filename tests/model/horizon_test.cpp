// M vanishes continuously as the light reaches the horizon (NEUMIP.md §1): with the cosine
// factored out of the decoder, M = cos θi · head, so dragging a light through the horizon
// dims it to black instead of popping from a bright value to 0.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "material/material.h"
#include "material/test_material.h"
#include "model/evaluate.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;

// The largest channel of M over a grid of positions, view directions and light azimuths, with
// the light at elevation cos θi = z.
float largestAt(const Material& m, float z) {
    float largest = 0.0f;
    const float r = std::sqrt(1.0f - z * z);
    for (int a = 0; a < 8; ++a) {
        const float phi = 0.785398f * a;
        const glm::vec3 wi(r * std::cos(phi), r * std::sin(phi), z);
        for (int v = 0; v < 5; ++v) {
            const float t = 0.3f * v, psi = 1.3f * v;
            const glm::vec3 wo(std::sin(t) * std::cos(psi), std::sin(t) * std::sin(psi), std::cos(t));
            for (int k = 0; k < 16; ++k) {
                const glm::vec2 uv((k % 4 + 0.37f) / 4.0f, (k / 4 + 0.61f) / 4.0f);
                for (float level : {0.0f, 2.5f}) {
                    const glm::vec3 M = evaluateAtLevel(m, uv, level, wi, wo);
                    largest = std::max({largest, M.x, M.y, M.z});
                }
            }
        }
    }
    return largest;
}

void expectVanishesAtTheHorizon(const Material& m, const std::string& name) {
    const float atTenDegrees = largestAt(m, 0.17f);
    ASSERT_GT(atTenDegrees, 1e-3f) << name << ": should be lit 10 degrees above the horizon";
    // Continuity: M = cos θi · f with f (what the decoder gives) bounded, so M falls in
    // proportion to cos θi. Near the horizon M / cos θi must stay within twice what it is at
    // 0.6 and 10 degrees (an HDR material's f may be large: specular's highlights reach ~30,
    // so the bound is relative, not absolute), and an unfactored decoder fails by orders of
    // magnitude (UnfactoredDecoderDoesNotVanish: M(1e-4) > 1e-2, i.e. f > 100).
    const float nearHorizon = largestAt(m, 1e-4f), atHalfDegree = largestAt(m, 1e-2f);
    const float slope = std::max(atHalfDegree / 1e-2f, atTenDegrees / 0.17f);
    EXPECT_LE(nearHorizon / 1e-4f, 2.0f * slope) << name << ": M / cos(theta_i) near the horizon";
    EXPECT_LT(nearHorizon, 0.05f * atHalfDegree + 1e-6f) << name << ": M must fall with cos(theta_i)";
    EXPECT_EQ(largestAt(m, 0.0f), 0.0f) << name << ": a light on the horizon gives nothing";
}

TEST(Horizon, FactoredCosineVanishesContinuously) {
    TestMaterialOptions o{.resolution = 16, .levels = 3};
    o.decoderLayout.cosineFactored = true;
    expectVanishesAtTheHorizon(makeTestMaterial(o), "test material");
}

TEST(Horizon, UnfactoredDecoderDoesNotVanish) {
    // The reason for the factor: the same weights without it stay bright just above the horizon,
    // and the checks above see it.
    const Material m = makeTestMaterial({.resolution = 16, .levels = 3});
    EXPECT_GT(largestAt(m, 1e-4f), 1e-2f);
    EXPECT_GT(largestAt(m, 1e-4f) / 1e-4f, 2.0f * largestAt(m, 0.17f) / 0.17f);
}

TEST(Horizon, EveryShippedMaterialVanishesContinuously) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(NEUMIP_SOURCE_DIR) / "materials")) {
        if (entry.path().extension() != ".neumip") continue;
        expectVanishesAtTheHorizon(loadMaterial(entry.path()), entry.path().filename().string());
        ++count;
    }
    EXPECT_GE(count, 5) << "the five shipped materials";
}

}  // namespace
}  // namespace neumip
