// Orbit camera math: conversion from scene cameras, orbit, zoom, pan.
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "expect_near.h"
#include "viewer/orbit_camera.h"

using namespace neumip;
using namespace neumip::viewer;

namespace {

using neumip::viewer::testing::expectNear;
using neumip::viewer::testing::kEps;

// Window pixel (origin top left) where `camera` sees `point`.
glm::vec2 project(const Camera& camera, glm::vec3 point, glm::vec2 viewport) {
    const glm::vec4 clip = camera.projection(viewport.x / viewport.y) * camera.view() * glm::vec4(point, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x + 1.0f) * 0.5f * viewport.x, (1.0f - ndc.y) * 0.5f * viewport.y};
}

}  // namespace

TEST(OrbitCamera, FromDefaultSceneCamera) {
    const Camera scene;  // (0, 2.5, 2.5) looking at the origin
    const OrbitCamera o = OrbitCamera::fromCamera(scene);
    EXPECT_NEAR(o.distance, 2.5f * std::sqrt(2.0f), kEps);
    EXPECT_NEAR(o.azimuth, 0.0f, kEps);
    EXPECT_NEAR(o.elevation, glm::quarter_pi<float>(), kEps);
    expectNear(o.camera().position, scene.position);
    expectNear(o.camera().target, scene.target);
}

TEST(OrbitCamera, RoundTripsArbitraryCamera) {
    Camera c;
    c.position = {-1.5f, 0.4f, -2.0f};
    c.target = {0.2f, -0.1f, 0.3f};
    c.fovDeg = 30.0f;
    const Camera back = OrbitCamera::fromCamera(c).camera();
    expectNear(back.position, c.position);
    expectNear(back.target, c.target);
    EXPECT_EQ(back.fovDeg, 30.0f);
}

TEST(OrbitCamera, OrbitKeepsDistanceAndTarget) {
    OrbitCamera o = OrbitCamera::fromCamera(Camera{});
    const float d = o.distance;
    o.orbit({37.0f, -12.0f});
    EXPECT_NEAR(glm::length(o.camera().position - o.target), d, kEps);
    // Dragging right turns the camera toward -x around the target (azimuth decreases).
    EXPECT_NEAR(o.azimuth, -37.0f * OrbitCamera::kRadiansPerPixel, kEps);
    EXPECT_NEAR(o.elevation, glm::quarter_pi<float>() - 12.0f * OrbitCamera::kRadiansPerPixel, kEps);
    EXPECT_LT(o.camera().position.x, 0.0f);
}

TEST(OrbitCamera, ElevationClampsShortOfThePoles) {
    OrbitCamera o = OrbitCamera::fromCamera(Camera{});
    o.orbit({0.0f, 1e5f});
    EXPECT_FLOAT_EQ(o.elevation, OrbitCamera::kMaxElevation);
    o.orbit({0.0f, -1e6f});
    EXPECT_FLOAT_EQ(o.elevation, -OrbitCamera::kMaxElevation);
    // A camera straight above (top view, up along -z) keeps its azimuth from the up vector.
    Camera top;
    top.position = {0, 3, 0};
    top.up = {0, 0, -1};
    const OrbitCamera t = OrbitCamera::fromCamera(top);
    EXPECT_NEAR(t.azimuth, 0.0f, kEps);
    EXPECT_FLOAT_EQ(t.elevation, OrbitCamera::kMaxElevation);
}

TEST(OrbitCamera, AzimuthWraps) {
    OrbitCamera o = OrbitCamera::fromCamera(Camera{});
    o.orbit({-2.0f * glm::pi<float>() / OrbitCamera::kRadiansPerPixel * 3.25f, 0.0f});  // 3.25 turns
    EXPECT_LE(std::abs(o.azimuth), glm::pi<float>());
    EXPECT_NEAR(o.azimuth, 0.5f * glm::pi<float>(), 1e-3f);
}

TEST(OrbitCamera, ZoomIsMultiplicativeAndClamped) {
    OrbitCamera o = OrbitCamera::fromCamera(Camera{});
    const float d = o.distance;
    o.zoom(OrbitCamera::kZoomStepsPerOctave);  // one octave in
    EXPECT_NEAR(o.distance, 0.5f * d, kEps);
    o.zoom(-2.0f * OrbitCamera::kZoomStepsPerOctave);
    EXPECT_NEAR(o.distance, 2.0f * d, kEps);
    o.zoom(1e4f);
    EXPECT_FLOAT_EQ(o.distance, OrbitCamera::kMinDistance);
    o.zoom(-1e4f);
    EXPECT_FLOAT_EQ(o.distance, OrbitCamera::kMaxDistance);
    // Orthographic views zoom by their extent.
    Camera ortho;
    ortho.type = Camera::Type::Orthographic;
    ortho.extent = 2.0f;
    OrbitCamera p = OrbitCamera::fromCamera(ortho);
    p.zoom(OrbitCamera::kZoomStepsPerOctave);
    EXPECT_NEAR(p.camera().extent, 1.0f, kEps);
}

TEST(OrbitCamera, PanKeepsThePointUnderTheCursor) {
    const glm::vec2 viewport(800.0f, 600.0f);
    for (Camera::Type type : {Camera::Type::Perspective, Camera::Type::Orthographic}) {
        Camera c;
        c.type = type;
        OrbitCamera o = OrbitCamera::fromCamera(c);
        const glm::vec3 before = o.target;
        const glm::vec2 drag(40.0f, -25.0f);
        o.pan(drag, viewport.y);
        // The old target lies in the plane through the target facing the camera: it moves exactly
        // with the cursor. Projection rounding: well below a pixel.
        const glm::vec2 seen = project(o.camera(), before, viewport);
        EXPECT_NEAR(seen.x, 0.5f * viewport.x + drag.x, 1e-2f);
        EXPECT_NEAR(seen.y, 0.5f * viewport.y + drag.y, 1e-2f);
        // The view direction does not change.
        expectNear(glm::normalize(o.camera().target - o.camera().position), glm::normalize(c.target - c.position));
    }
}
