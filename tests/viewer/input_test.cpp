// What mouse and keys do to the viewer state (viewer/input.h), without a window.
#include <gtest/gtest.h>

#include "expect_near.h"
#include "viewer/input.h"
#include "viewer/light_mapping.h"
#include "viewer/orbit_camera.h"

using namespace neumip;
using namespace neumip::viewer;

namespace {

using neumip::viewer::testing::expectNear;
using neumip::viewer::testing::kEps;

ViewerState startState() {
    ViewerState state;
    state.shot.material = "/materials/a.neumip";
    state.shot.camera.position = {0.0f, 1.0f, 3.0f};
    state.initial = state.shot;
    return state;
}

InputFrame frameAt(glm::vec2 cursor) {
    InputFrame in;
    in.windowSize = {800.0f, 600.0f};
    in.cursor = cursor;
    in.cursorValid = true;
    return in;
}

}  // namespace

TEST(Input, LeftDragSetsTheLightByTheMapping) {
    ViewerState state = startState();
    InputFrame in = frameAt({700.0f, 300.0f});  // right of the centre, on the disk's rim (radius 300)
    in.left = true;
    const InputActions a = applyInput(state, in);
    EXPECT_TRUE(a.draggingLight);
    expectNear(state.shot.light.direction, {1.0f, 0.0f, 0.0f});
    // A point light sits at lightDistance from the target along the same direction.
    state.shot.light.type = Light::Type::Point;
    state.lightDistance = 2.0f;
    state.shot.camera.target = {0.5f, 0.0f, 0.0f};
    in.cursor = {400.0f, 300.0f};  // the centre: zenith
    applyInput(state, in);
    expectNear(state.shot.light.position, {0.5f, 2.0f, 0.0f});
}

TEST(Input, LightFrameFollowsTheOrbitedCamera) {
    ViewerState state = startState();
    state.shot.camera.position = {3.0f, 1.0f, 0.0f};  // azimuth 90°: screen right is -z
    InputFrame in = frameAt({700.0f, 300.0f});
    in.left = true;
    applyInput(state, in);
    expectNear(state.shot.light.direction, {0.0f, 0.0f, -1.0f});
}

TEST(Input, PanelKeepsTheMouse) {
    ViewerState state = startState();
    const Shot before = state.shot;
    InputFrame in = frameAt({700.0f, 300.0f});
    in.left = in.right = true;
    in.cursorDelta = {10.0f, 5.0f};
    in.wheel = 3.0f;
    in.uiWantsMouse = true;
    const InputActions a = applyInput(state, in);
    EXPECT_FALSE(a.draggingLight);
    EXPECT_EQ(state.shot.light.direction, before.light.direction);
    EXPECT_EQ(state.shot.camera.position, before.camera.position);
}

TEST(Input, RightDragOrbitsScrollZoomsMiddleDragPans) {
    ViewerState state = startState();
    const float distance = glm::length(state.shot.camera.position);
    InputFrame in = frameAt({400.0f, 300.0f});
    in.right = true;
    in.cursorDelta = {50.0f, 0.0f};
    applyInput(state, in);
    EXPECT_NEAR(glm::length(state.shot.camera.position - state.shot.camera.target), distance, kEps);
    EXPECT_LT(state.shot.camera.position.x, 0.0f);  // dragging right turns the camera toward -x

    in.right = false;
    in.cursorDelta = {0.0f, 0.0f};
    in.wheel = OrbitCamera::kZoomStepsPerOctave;
    applyInput(state, in);
    EXPECT_NEAR(glm::length(state.shot.camera.position - state.shot.camera.target), 0.5f * distance, kEps);

    in.wheel = 0.0f;
    in.middle = true;
    in.cursorDelta = {0.0f, 20.0f};
    const glm::vec3 target = state.shot.camera.target;
    applyInput(state, in);
    EXPECT_GT(glm::length(state.shot.camera.target - target), 0.0f);
    // Dragging down moves the scene down: the target goes up the screen, i.e. up in the world here.
    EXPECT_GT(state.shot.camera.target.y, target.y);
}

TEST(Input, StillMouseLeavesASceneCameraExact) {
    ViewerState state = startState();
    state.shot.camera.position = {0.1234567f, 2.3456789f, 1.1111111f};
    state.shot.camera.up = {0.0f, 0.0f, -1.0f};  // not the orbit camera's up
    const Camera before = state.shot.camera;
    InputFrame in = frameAt({10.0f, 10.0f});
    in.right = in.middle = true;  // buttons held, but no motion
    applyInput(state, in);
    EXPECT_EQ(state.shot.camera.position, before.position);
    EXPECT_EQ(state.shot.camera.up, before.up);
}

TEST(Input, FlatModeMouseSetsWi) {
    ViewerState state = startState();
    state.shot.mode = ShotMode::Flat;
    InputFrame in = frameAt({100.0f, 300.0f});  // left of the centre, on the rim
    in.left = true;
    applyInput(state, in);
    EXPECT_NEAR(state.shot.wi.x, -0.999f, kEps);
    EXPECT_NEAR(state.shot.wi.y, 0.0f, kEps);
    EXPECT_LT(glm::dot(state.shot.wi, state.shot.wi), 1.0f);
}

TEST(Input, KeysAndReset) {
    ViewerState state = startState();
    state.shot.material = "/materials/b.neumip";
    state.shot.camera.position = {5.0f, 5.0f, 5.0f};
    state.shot.exposure = 2.0f;
    InputFrame in = frameAt({0.0f, 0.0f});
    in.keyScreenshot = in.keyFullscreen = in.keyQuit = in.keyPanel = in.keyReset = true;
    InputActions a = applyInput(state, in);
    EXPECT_TRUE(a.screenshot);
    EXPECT_TRUE(a.fullscreen);
    EXPECT_TRUE(a.quit);
    EXPECT_FALSE(state.showPanel);
    EXPECT_EQ(state.shot.camera.position, state.initial.camera.position);
    EXPECT_EQ(state.shot.exposure, state.initial.exposure);
    EXPECT_EQ(state.shot.material, "/materials/b.neumip");  // reset keeps the material on screen

    // Typing in a panel field: the keys are the field's.
    in.uiWantsKeyboard = true;
    a = applyInput(state, in);
    EXPECT_FALSE(a.screenshot || a.fullscreen || a.quit);
    EXPECT_FALSE(state.showPanel);
}

TEST(Input, ArrowKeysPanTheView) {
    ViewerState state = startState();
    InputFrame in = frameAt({0.0f, 0.0f});
    in.keyPan = {1.0f, 0.0f};  // right arrow: the view moves right, +x for the default camera
    in.seconds = 0.5f;
    applyInput(state, in);
    EXPECT_GT(state.shot.camera.target.x, 0.0f);
    EXPECT_NEAR(state.shot.camera.target.y, 0.0f, kEps);
}
