#include "viewer/input.h"

#include "viewer/light_mapping.h"
#include "viewer/orbit_camera.h"

namespace neumip::viewer {

void setLightFromCursor(ViewerState& state, glm::vec2 cursor, glm::vec2 windowSize) {
    Shot& s = state.shot;
    if (s.mode == ShotMode::Flat) {
        // Texture space: the disk is the local xy of ωi (x right, y up the image); 0.999 keeps
        // x² + y² < 1, the scene format's bound.
        s.wi = 0.999f * cursorToDisk(cursor, windowSize);
        return;
    }
    const float azimuth = OrbitCamera::fromCamera(s.camera).azimuth;
    const glm::vec3 d = cursorToLightDirection(cursor, windowSize, azimuth);
    if (s.light.type == Light::Type::Directional) s.light.direction = d;
    else s.light.position = s.camera.target + state.lightDistance * d;
}

InputActions applyInput(ViewerState& state, const InputFrame& in) {
    InputActions actions;
    Shot& s = state.shot;
    if (!in.uiWantsMouse) {
        actions.draggingLight = in.left;
        if (in.left && in.cursorValid) setLightFromCursor(state, in.cursor, in.windowSize);
        if (s.mode == ShotMode::Mesh) {
            OrbitCamera orbit = OrbitCamera::fromCamera(s.camera);
            const bool moving = in.cursorDelta != glm::vec2(0.0f);
            bool moved = false;
            if (in.right && moving) orbit.orbit(in.cursorDelta), moved = true;
            if (in.middle && moving) orbit.pan(in.cursorDelta, in.windowSize.y), moved = true;
            if (in.wheel != 0.0f) orbit.zoom(in.wheel), moved = true;
            // Only a real move rewrites the camera, so a scene's camera stays exact until touched.
            if (moved) s.camera = orbit.camera();
        }
    }
    if (in.uiWantsKeyboard) return actions;
    actions.screenshot = in.keyScreenshot;
    actions.fullscreen = in.keyFullscreen;
    actions.quit = in.keyQuit;
    if (in.keyReset) resetView(state);
    if (in.keyPanel) state.showPanel = !state.showPanel;
    if (s.mode == ShotMode::Mesh && in.keyPan != glm::vec2(0.0f)) {
        OrbitCamera orbit = OrbitCamera::fromCamera(s.camera);
        // Arrow right moves the view right, so the scene moves left: a drag of the opposite sign.
        orbit.pan(glm::vec2(-in.keyPan.x, in.keyPan.y) * kKeyPanPixelsPerSecond * in.seconds, in.windowSize.y);
        s.camera = orbit.camera();
    }
    return actions;
}

void resetView(ViewerState& state) {
    const std::filesystem::path material = state.shot.material;
    state.shot = state.initial;
    state.shot.material = material;
    if (state.shot.light.type == Light::Type::Point)
        state.lightDistance = glm::length(state.shot.light.position - state.shot.camera.target);
}

}  // namespace neumip::viewer
