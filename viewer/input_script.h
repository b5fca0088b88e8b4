#pragma once
// A replayable interaction for the benchmark (`neumip-view --input-script FILE.json`, format in
// docs/viewer.md): steps that inject synthetic input frames (mouse drags, scrolls) or panel actions
// (material switch, option toggles) and waits. The viewer applies each frame's InputFrame directly,
// bypassing the window's input.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "viewer/input.h"

namespace neumip::viewer {

struct InputScriptError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ScriptStep {
    enum class Action { Wait, WaitIdle, DragLight, Orbit, Pan, Zoom, Material, Toggle };
    Action action = Action::Wait;
    std::string phase;            // what the frames of this step are summarised under
    int frames = 1;               // wait and the motions: frames the step lasts
    glm::vec2 from{0.5f}, to{0.5f};  // drag_light: cursor path in window fractions (0,0 top left)
    glm::vec2 pixels{0.0f};       // orbit, pan: the whole drag in window pixels (x right, y down)
    float steps = 0.0f;           // zoom: scroll steps in all (> 0 zooms in)
    std::string name;             // material: its name (folder name, with or without .neumip);
                                  // toggle: "offset" or "shadow"
    double timeoutSeconds = 60.0; // material, toggle, wait_idle: give up waiting for idle after this
    // Material, toggle and wait_idle steps last until the viewer is idle (no background work, the
    // image up to date at full size).
    bool untilIdle() const { return action == Action::WaitIdle || action == Action::Material || action == Action::Toggle; }
};

struct InputScript {
    std::vector<ScriptStep> steps;
};

// Throws InputScriptError with one line naming the file and the field ("FILE: field "steps[2].frames": ...").
InputScript parseInputScript(const nlohmann::json& document, const std::string& file);
InputScript loadInputScript(const std::filesystem::path& file);

// The synthetic input of frame k (0-based) of a motion step (drag_light, orbit, pan, zoom) in a
// window of `windowSize`; other steps give an InputFrame with no buttons and no motion.
InputFrame scriptInput(const ScriptStep& step, int k, glm::vec2 windowSize, float seconds);

}  // namespace neumip::viewer
