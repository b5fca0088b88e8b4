#pragma once
// Mouse and keys -> edits of the viewer state (docs/viewer.md, "Controls"). The frame loop fills
// an InputFrame from the window each frame; everything that follows from it is here, without a
// window, so it is unit-tested.
#include <glm/glm.hpp>

#include "viewer/viewer_state.h"

namespace neumip::viewer {

struct InputFrame {
    glm::vec2 windowSize{0.0f};  // window coordinates (what the cursor is measured in)
    glm::vec2 cursor{0.0f};      // origin top left, y down
    bool cursorValid = false;    // false while the cursor is not over the window
    glm::vec2 cursorDelta{0.0f}; // since the last frame
    bool left = false, right = false, middle = false;  // buttons held
    float wheel = 0.0f;          // scroll steps this frame, > 0 away from the user
    bool uiWantsMouse = false;   // the panel has the mouse (hovered or dragging a widget)
    bool uiWantsKeyboard = false;
    // Keys pressed this frame.
    bool keyScreenshot = false, keyReset = false, keyFullscreen = false, keyPanel = false, keyQuit = false;
    glm::vec2 keyPan{0.0f};      // arrow keys held: x right, y up, each -1, 0 or 1
    float seconds = 0.0f;        // since the last frame
};

struct InputActions {
    bool screenshot = false, fullscreen = false, quit = false;
    bool draggingLight = false;
};

// Pan speed of the arrow keys, in window pixels per second of holding.
constexpr float kKeyPanPixelsPerSecond = 300.0f;

// Applies the frame's input to state.shot (light, camera) and state.showPanel; returns what the
// window has to do.
InputActions applyInput(ViewerState& state, const InputFrame& in);

// Sets the light of state.shot from a cursor position (the mapping of viewer/light_mapping.h).
void setLightFromCursor(ViewerState& state, glm::vec2 cursor, glm::vec2 windowSize);

// R: camera, light and settings back to state.initial; the current material stays.
void resetView(ViewerState& state);

}  // namespace neumip::viewer
