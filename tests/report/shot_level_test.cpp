// The analytic footprint of the evaluation views against the views' own scene file.
#include <cmath>

#include <gtest/gtest.h>

#include "report/shot_level.h"

using namespace neumip;

namespace {

Material pyramidOnly(int resolution, int levels) {
    Material m;
    m.baseRadius = 0.5f;
    m.pyramid.resolution = resolution;
    m.pyramid.levels.resize(levels);
    return m;
}

Shot topView(float uvScale, float extent, int size) {
    Shot s;
    s.width = s.height = size;
    s.uvScale = glm::vec2(uvScale);
    s.camera.type = Camera::Type::Orthographic;
    s.camera.position = {0.0f, 2.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.extent = extent;
    return s;
}

}  // namespace

TEST(ShotLevel, HeadOnOnePeriodAcrossTheImageIsLevelZero) {
    // uv_scale 2 puts a period on one world unit; extent 1 shows it on 256 pixels = 256 texels.
    const Material m = pyramidOnly(256, 8);
    EXPECT_NEAR(planeTexelsPerPixel(topView(2.0f, 1.0f, 256), 256), 1.0, 1e-6);
    EXPECT_NEAR(planeShotLevel(topView(2.0f, 1.0f, 256), m), 0.0f, 1e-5);
    // 128 periods across: 128 texels per pixel, σ = 64 = σ0 2^7, the coarsest level of 8.
    EXPECT_NEAR(planeShotLevel(topView(256.0f, 1.0f, 256), m), 7.0f, 1e-5);
    // Magnified: clamped to 0. Past the coarsest level: clamped to L - 1.
    EXPECT_EQ(planeShotLevel(topView(2.0f, 0.25f, 256), m), 0.0f);
    EXPECT_EQ(planeShotLevel(topView(4096.0f, 1.0f, 256), m), 7.0f);
}

TEST(ShotLevel, TiltStretchesTheFootprintByOneOverCosine) {
    Shot s = topView(2.0f, 1.0f, 256);
    const float t = 60.0f * float(M_PI) / 180.0f;
    s.camera.position = {0.0f, 2.0f * std::cos(t), 2.0f * std::sin(t)};
    EXPECT_NEAR(planeTiltDegrees(s), 60.0, 1e-4);
    EXPECT_NEAR(planeTexelsPerPixel(s, 256), 2.0, 1e-5);  // 1 / cos 60°
    EXPECT_NEAR(planeShotLevel(s, pyramidOnly(256, 8)), 1.0f, 1e-5);
}

TEST(ShotLevel, OnlyOrthographicPlaneShotsHaveOne) {
    Shot s = topView(2.0f, 1.0f, 256);
    s.camera.type = Camera::Type::Perspective;
    EXPECT_TRUE(std::isnan(planeTexelsPerPixel(s, 256)));
}

TEST(ShotLevel, EvaluationViewsSpanTheLevels) {
    // The evaluation set must reach past level 0 (magnified), level 0 and the coarsest level.
    const std::vector<Shot> views = loadScene(NEUMIP_SOURCE_DIR "/scenes/evaluation/plane_views.json");
    const Material m = pyramidOnly(256, 8);
    bool magnified = false, finest = false, coarsest = false;
    for (const Shot& v : views) {
        const double rho = planeTexelsPerPixel(v, 256);
        magnified |= rho < 0.5;
        finest |= std::abs(rho - 1.0) < 1e-3;
        coarsest |= planeShotLevel(v, m) == 7.0f;
    }
    EXPECT_TRUE(magnified);
    EXPECT_TRUE(finest);
    EXPECT_TRUE(coarsest);
}
