// The mouse -> light mapping of docs/viewer.md: centre, corners, rim, outside the window.
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "expect_near.h"
#include "viewer/light_mapping.h"

using namespace neumip::viewer;

namespace {

using neumip::viewer::testing::expectNear;
using neumip::viewer::testing::kEps;

const glm::vec2 kSquare(600.0f, 600.0f);
const glm::vec2 kWide(800.0f, 400.0f);

}  // namespace

TEST(LightMapping, CentreIsZenith) {
    expectNear(cursorToLightDirection(0.5f * kSquare, kSquare, 0.0f), {0, 1, 0});
    expectNear(cursorToLightDirection(0.5f * kWide, kWide, 1.234f), {0, 1, 0});
}

TEST(LightMapping, EdgeMidpointsAreHorizonInGroundFrame) {
    // Camera at azimuth 0 sits on +z looking toward -z: right is +x, "up the screen" is -z.
    expectNear(cursorToLightDirection({600, 300}, kSquare, 0.0f), {1, 0, 0});
    expectNear(cursorToLightDirection({0, 300}, kSquare, 0.0f), {-1, 0, 0});
    expectNear(cursorToLightDirection({300, 0}, kSquare, 0.0f), {0, 0, -1});
    expectNear(cursorToLightDirection({300, 600}, kSquare, 0.0f), {0, 0, 1});
}

TEST(LightMapping, CornersClampToRimAtDiagonals) {
    const float h = std::sqrt(0.5f);
    expectNear(cursorToLightDirection({0, 0}, kSquare, 0.0f), {-h, 0, -h});        // top left
    expectNear(cursorToLightDirection({600, 0}, kSquare, 0.0f), {h, 0, -h});       // top right
    expectNear(cursorToLightDirection({0, 600}, kSquare, 0.0f), {-h, 0, h});       // bottom left
    expectNear(cursorToLightDirection({600, 600}, kSquare, 0.0f), {h, 0, h});      // bottom right
    // A wide window's disk is inscribed in its height: the corners are past the rim too.
    const glm::vec3 d = cursorToLightDirection({800, 0}, kWide, 0.0f);
    EXPECT_NEAR(d.y, 0.0f, kEps);
    EXPECT_NEAR(d.x / -d.z, 400.0f / 200.0f, kEps);  // along the ray from the centre to the corner
}

TEST(LightMapping, OutsideTheWindowStaysOnTheRim) {
    expectNear(cursorToLightDirection({5000, 300}, kSquare, 0.0f), {1, 0, 0});
    expectNear(cursorToLightDirection({-100, -100}, kSquare, 0.0f), cursorToLightDirection({0, 0}, kSquare, 0.0f));
    for (glm::vec2 c : {glm::vec2(-1e6f, 5.0f), glm::vec2(300.0f, 1e6f), glm::vec2(-3.0f, -7.0f)}) {
        const glm::vec3 d = cursorToLightDirection(c, kWide, 0.7f);
        EXPECT_NEAR(glm::length(d), 1.0f, kEps);
        EXPECT_GE(d.y, 0.0f);  // never below the horizon
    }
}

TEST(LightMapping, InsideIsOrthographicLift) {
    // Half way to the right edge of the disk: 60° from the zenith (cos = sqrt(1 - 0.25)).
    const glm::vec3 d = cursorToLightDirection({450, 300}, kSquare, 0.0f);
    expectNear(d, {0.5f, std::sqrt(0.75f), 0.0f});
}

TEST(LightMapping, FollowsCameraAzimuth) {
    // Camera on +x (azimuth 90°) looking toward -x: screen right is -z, screen up is -x.
    const float az = glm::half_pi<float>();
    expectNear(cursorToLightDirection({600, 300}, kSquare, az), {0, 0, -1});
    expectNear(cursorToLightDirection({300, 0}, kSquare, az), {-1, 0, 0});
}

TEST(LightMapping, ZeroSizeWindowGivesZenith) {
    expectNear(cursorToLightDirection({10, 10}, {0, 0}, 0.0f), {0, 1, 0});
    expectNear(cursorToLightDirection({10, 10}, {640, 0}, 0.0f), {0, 1, 0});
}

TEST(LightMapping, IndicatorInvertsMapping) {
    for (glm::vec2 c : {glm::vec2(123, 456), glm::vec2(300, 300), glm::vec2(590, 20)}) {
        const float az = 0.4f;
        const glm::vec2 disk = lightDirectionToDisk(cursorToLightDirection(c, kSquare, az), az);
        const glm::vec2 back = diskToCursor(disk, kSquare);
        const glm::vec2 onDisk = diskToCursor(cursorToDisk(c, kSquare), kSquare);  // corners clamp first
        EXPECT_NEAR(back.x, onDisk.x, 1e-3f);
        EXPECT_NEAR(back.y, onDisk.y, 1e-3f);
    }
    // A light below the horizon is drawn on the rim, in its azimuth.
    const glm::vec2 below = lightDirectionToDisk({1, -1, 0}, 0.0f);
    EXPECT_NEAR(below.x, 1.0f, kEps);
    EXPECT_NEAR(below.y, 0.0f, kEps);
}
