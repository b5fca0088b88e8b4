// The interaction benchmark's script format (viewer/input_script.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "viewer/input_script.h"

using namespace neumip::viewer;
using Action = ScriptStep::Action;

namespace {

InputScript parse(const char* text) { return parseInputScript(nlohmann::json::parse(text), "s.json"); }

// The message of the refusal of `text`.
std::string refusal(const char* text) {
    try {
        parse(text);
    } catch (const InputScriptError& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

TEST(InputScript, ParsesEveryAction) {
    const InputScript s = parse(R"({"steps": [
        {"action": "drag_light", "from": [0.2, 0.3], "to": [0.8, 0.6], "frames": 10},
        {"action": "wait_idle", "timeout_s": 5},
        {"action": "orbit", "pixels": [300, -20], "frames": 4},
        {"action": "pan", "pixels": [10, 0], "frames": 2, "phase": "sideways"},
        {"action": "zoom", "steps": -2.5, "frames": 5},
        {"action": "material", "name": "cliff"},
        {"action": "toggle", "option": "shadow"},
        {"action": "wait", "frames": 3}]})");
    ASSERT_EQ(s.steps.size(), 8u);
    EXPECT_EQ(s.steps[0].action, Action::DragLight);
    EXPECT_EQ(s.steps[0].phase, "drag light");
    EXPECT_EQ(s.steps[0].frames, 10);
    EXPECT_EQ(s.steps[0].from, glm::vec2(0.2f, 0.3f));
    EXPECT_EQ(s.steps[0].to, glm::vec2(0.8f, 0.6f));
    EXPECT_EQ(s.steps[1].action, Action::WaitIdle);
    EXPECT_EQ(s.steps[1].phase, "idle refine");
    EXPECT_DOUBLE_EQ(s.steps[1].timeoutSeconds, 5.0);
    EXPECT_TRUE(s.steps[1].untilIdle());
    EXPECT_EQ(s.steps[2].pixels, glm::vec2(300.0f, -20.0f));
    EXPECT_EQ(s.steps[3].phase, "sideways");
    EXPECT_FLOAT_EQ(s.steps[4].steps, -2.5f);
    EXPECT_EQ(s.steps[5].name, "cliff");
    EXPECT_TRUE(s.steps[5].untilIdle());
    EXPECT_EQ(s.steps[6].name, "shadow");
    EXPECT_EQ(s.steps[6].phase, "toggle");
    EXPECT_EQ(s.steps[7].frames, 3);
    EXPECT_FALSE(s.steps[7].untilIdle());
}

TEST(InputScript, RefusesBadInputNamingFileAndField) {
    EXPECT_EQ(refusal(R"({"steps": []})"), "s.json: field \"steps\": must hold at least one step");
    EXPECT_EQ(refusal(R"({"step": []})"), "s.json: field \"step\": unknown key (known: steps)");
    EXPECT_EQ(refusal(R"({"steps": [{"action": "wait", "frames": 0}]})"),
              "s.json: field \"steps[0].frames\": 0 is outside 1..100000");
    EXPECT_EQ(refusal(R"({"steps": [{"action": "wait", "frames": 1}, {"action": "drag_light", "from": [0.1], "to": [1, 1], "frames": 2}]})"),
              "s.json: field \"steps[1].from\": must be an array of two numbers");
    EXPECT_EQ(refusal(R"({"steps": [{"action": "fly"}]})"),
              "s.json: field \"steps[0].action\": unknown action \"fly\" (wait, wait_idle, drag_light, orbit, pan, zoom, "
              "material, toggle)");
    EXPECT_EQ(refusal(R"({"steps": [{"action": "toggle", "option": "vsync"}]})"),
              "s.json: field \"steps[0].option\": unknown option \"vsync\" (offset, shadow)");
    EXPECT_EQ(refusal(R"({"steps": [{"action": "orbit", "pixels": [1, 2], "frame": 3}]})"),
              "s.json: field \"steps[0].frame\": unknown key (known: action, phase, frames, pixels)");
    EXPECT_EQ(refusal(R"({"steps": [{"action": "zoom", "frames": 3}]})"), "s.json: field \"steps[0].steps\": missing");
}

TEST(InputScript, LoadNamesTheFile) {
    const auto file = std::filesystem::temp_directory_path() / ("neumip_input_script_" + std::to_string(::getpid()) + ".json");
    std::ofstream(file) << R"({"steps": [{"action": "material"}]})";
    try {
        loadInputScript(file);
        ADD_FAILURE() << "accepted";
    } catch (const InputScriptError& e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ": field \"steps[0].name\": missing");
    }
    std::filesystem::remove(file);
    EXPECT_THROW(loadInputScript(file), InputScriptError);  // not found
}

TEST(InputScript, DragFramesRunFromStartToEnd) {
    ScriptStep drag;
    drag.action = Action::DragLight;
    drag.from = {0.25f, 0.5f};
    drag.to = {0.75f, 0.5f};
    drag.frames = 3;
    const glm::vec2 window(800.0f, 600.0f);
    const InputFrame first = scriptInput(drag, 0, window, 0.016f);
    EXPECT_TRUE(first.left);
    EXPECT_FALSE(first.uiWantsMouse);
    EXPECT_EQ(first.cursor, glm::vec2(200.0f, 300.0f));
    EXPECT_EQ(scriptInput(drag, 1, window, 0.016f).cursor, glm::vec2(400.0f, 300.0f));
    const InputFrame last = scriptInput(drag, 2, window, 0.016f);
    EXPECT_EQ(last.cursor, glm::vec2(600.0f, 300.0f));
    EXPECT_EQ(last.cursorDelta, glm::vec2(200.0f, 0.0f));
}

TEST(InputScript, OrbitAndZoomSpreadOverTheirFrames) {
    ScriptStep orbit;
    orbit.action = Action::Orbit;
    orbit.pixels = {300.0f, -60.0f};
    orbit.frames = 3;
    const InputFrame in = scriptInput(orbit, 1, {800.0f, 600.0f}, 0.016f);
    EXPECT_TRUE(in.right);
    EXPECT_FALSE(in.left);
    EXPECT_EQ(in.cursorDelta, glm::vec2(100.0f, -20.0f));
    ScriptStep zoom;
    zoom.action = Action::Zoom;
    zoom.steps = 2.0f;
    zoom.frames = 4;
    EXPECT_FLOAT_EQ(scriptInput(zoom, 0, {800.0f, 600.0f}, 0.016f).wheel, 0.5f);
    ScriptStep wait;
    const InputFrame still = scriptInput(wait, 0, {800.0f, 600.0f}, 0.016f);
    EXPECT_FALSE(still.left || still.right || still.middle);
    EXPECT_EQ(still.cursorDelta, glm::vec2(0.0f));
}
