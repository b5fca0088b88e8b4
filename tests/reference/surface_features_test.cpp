// The starting latents' features (reference/surface_features.h) on a heightfield with a known
// answer: heights, normals, albedo and visibility where they are exact, in the v-up texel order.
#include <cmath>

#include <gtest/gtest.h>

#include "reference/surface_features.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

// An 8-texel height image: 1 for v < 0.5, 0.25 above, H = 0.5. Bilinear between texel centres,
// so the surface is flat for v in [1/16, 7/16] (top) and [9/16, 15/16] (a trench 0.375 deep),
// with planar walls of slope 3 between. A flip of the rows or a swap of u and v moves every
// value. Albedo (0.2, 0.5, 0.8).
constexpr float kLow = 64.0f / 255.0f;  // 0.25 as the 8-bit PNG stores it

MaterialSource terrace() {
    const auto dir = testing::temporaryFolder("surface_features");
    testing::writeHeightImage(dir / "height.png", 8, [](float, float v) { return v < 0.5f ? 1.0f : 0.25f; });
    nlohmann::json object = {{"kind", "heightfield"}, {"height", "height.png"}, {"height_scale", 0.5},
                             {"albedo", {0.2, 0.5, 0.8}}};
    return parseSource(object, dir, "test");
}

TEST(SurfaceFeatures, PlateausAndWallsGiveTheirHeightsNormalsAlbedoAndVisibility) {
    SurfaceFeatureOptions o;
    o.resolution = 16;
    o.samplesPerAxis = 4;
    o.visibilityRays = 16;
    o.threads = 1;
    const Texture t = surfaceFeatures(terrace(), o);
    ASSERT_EQ(t.size, 16);
    ASSERT_EQ(t.channels, int(kSurfaceFeatureNames.size()));
    // Rows 11 and 12 mirror each other about the trench's middle (v = 3/4): their visibilities,
    // 16 x 256 rays each, agree to 0.011 (one standard deviation of the difference).
    double row11 = 0.0, row12 = 0.0;
    for (int i = 0; i < 16; ++i) row11 += t.at(i, 11, 6) / 16.0, row12 += t.at(i, 12, 6) / 16.0;
    EXPECT_NEAR(row11, row12, 0.04);
    for (int i = 0; i < 16; ++i) {
        for (int j : {3, 4}) {  // the top plateau: nothing above it
            EXPECT_NEAR(t.at(i, j, 0), 1.0f, 1e-4f) << i << "," << j;
            EXPECT_NEAR(t.at(i, j, 6), 1.0f, 1e-6f) << i << "," << j;
        }
        for (int j : {11, 12}) {  // the trench floor: the walls hide part of the sky
            EXPECT_NEAR(t.at(i, j, 0), kLow, 1e-4f) << i << "," << j;
            EXPECT_GT(t.at(i, j, 6), 0.3f) << i << "," << j;
            EXPECT_LT(t.at(i, j, 6), 0.9f) << i << "," << j;
        }
        for (int j : {3, 4, 11, 12}) {
            EXPECT_NEAR(t.at(i, j, 1), 0.0f, 1e-4f);
            EXPECT_NEAR(t.at(i, j, 2), 0.0f, 1e-4f);
        }
        // Walls: descending toward +v at v = 1/2 (normal (0, 3, 1)/sqrt(10)), rising at v = 1.
        const float ny = 3.0f / std::sqrt(10.0f);
        for (int j : {7, 8}) EXPECT_NEAR(t.at(i, j, 2), ny, 1e-3f) << i << "," << j;
        for (int j : {0, 15}) EXPECT_NEAR(t.at(i, j, 2), -ny, 1e-3f) << i << "," << j;
        // At the row's centre 1 - (1 - low) / 4; the 16 jittered positions average to it within
        // about 0.011 (one standard deviation).
        EXPECT_NEAR(t.at(i, 7, 0), 1.0f - (1.0f - kLow) / 4.0f, 0.05f);
        for (int j = 0; j < 16; ++j) {
            EXPECT_NEAR(t.at(i, j, 3), 0.2f, 1e-5f);
            EXPECT_NEAR(t.at(i, j, 4), 0.5f, 1e-5f);
            EXPECT_NEAR(t.at(i, j, 5), 0.8f, 1e-5f);
        }
    }
}

}  // namespace
}  // namespace neumip::reference
