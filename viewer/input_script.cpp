#include "viewer/input_script.h"

#include <fmt/format.h>

#include "json/field_reader.h"

namespace neumip::viewer {
namespace {

using Action = ScriptStep::Action;

struct ActionName {
    const char* name;
    Action action;
    const char* phase;  // default phase
};
constexpr ActionName kActions[] = {
    {"wait", Action::Wait, "idle"},
    {"wait_idle", Action::WaitIdle, "idle refine"},
    {"drag_light", Action::DragLight, "drag light"},
    {"orbit", Action::Orbit, "orbit"},
    {"pan", Action::Pan, "pan"},
    {"zoom", Action::Zoom, "zoom"},
    {"material", Action::Material, "material switch"},
    {"toggle", Action::Toggle, "toggle"},
};

glm::vec2 vec2(const JsonField& f, float lo, float hi) {
    const std::vector<float> v = f.numbers();
    if (v.size() != 2) f.fail("must be an array of two numbers");
    for (float x : v)
        if (x < lo || x > hi) f.fail(fmt::format("must lie in [{}, {}]", lo, hi));
    return {v[0], v[1]};
}

ScriptStep parseStep(const JsonField& f) {
    f.object();
    ScriptStep s;
    const std::string action = f["action"].string();
    const ActionName* known = nullptr;
    for (const ActionName& a : kActions)
        if (action == a.name) known = &a;
    if (!known)
        f["action"].fail(fmt::format("unknown action \"{}\" (wait, wait_idle, drag_light, orbit, pan, zoom, material, toggle)", action));
    s.action = known->action;
    s.phase = known->phase;
    if (auto p = f.find("phase")) s.phase = p->string();
    switch (s.action) {
    case Action::Wait:
        f.onlyKeys({"action", "phase", "frames"});
        s.frames = f["frames"].integer(1, 100000);
        break;
    case Action::WaitIdle:
        f.onlyKeys({"action", "phase", "timeout_s"});
        break;
    case Action::DragLight:
        f.onlyKeys({"action", "phase", "frames", "from", "to"});
        s.frames = f["frames"].integer(1, 100000);
        s.from = vec2(f["from"], -1.0f, 2.0f);
        s.to = vec2(f["to"], -1.0f, 2.0f);
        break;
    case Action::Orbit:
    case Action::Pan:
        f.onlyKeys({"action", "phase", "frames", "pixels"});
        s.frames = f["frames"].integer(1, 100000);
        s.pixels = vec2(f["pixels"], -1e5f, 1e5f);
        break;
    case Action::Zoom:
        f.onlyKeys({"action", "phase", "frames", "steps"});
        s.frames = f["frames"].integer(1, 100000);
        s.steps = float(f["steps"].number(-100.0, 100.0));
        break;
    case Action::Material:
        f.onlyKeys({"action", "phase", "name", "timeout_s"});
        s.name = f["name"].string();
        if (s.name.empty()) f["name"].fail("must not be empty");
        break;
    case Action::Toggle:
        f.onlyKeys({"action", "phase", "option", "timeout_s"});
        s.name = f["option"].string();
        if (s.name != "offset" && s.name != "shadow") f["option"].fail(fmt::format("unknown option \"{}\" (offset, shadow)", s.name));
        break;
    }
    if (auto t = f.find("timeout_s")) s.timeoutSeconds = t->number(0.0, 3600.0);
    return s;
}

}  // namespace

InputScript parseInputScript(const nlohmann::json& document, const std::string& file) {
    const JsonField root(file, raiseError<InputScriptError>, document);
    root.object();
    root.onlyKeys({"steps"});
    const JsonField steps = root["steps"];
    steps.array();
    if (steps.size() == 0) steps.fail("must hold at least one step");
    InputScript script;
    for (size_t k = 0; k < steps.size(); ++k) script.steps.push_back(parseStep(steps[k]));
    return script;
}

InputScript loadInputScript(const std::filesystem::path& file) {
    return parseInputScript(readJsonFile(file, raiseError<InputScriptError>), file.string());
}

InputFrame scriptInput(const ScriptStep& step, int k, glm::vec2 windowSize, float seconds) {
    InputFrame in;
    in.windowSize = windowSize;
    in.cursor = 0.5f * windowSize;
    in.cursorValid = true;
    in.seconds = seconds;
    const float n = float(std::max(1, step.frames));
    switch (step.action) {
    case Action::DragLight: {
        // frames - 1 moves from `from` to `to`, so the last frame lies on `to`.
        const float t = step.frames > 1 ? float(k) / (n - 1.0f) : 1.0f;
        in.cursor = glm::mix(step.from, step.to, t) * windowSize;
        in.cursorDelta = k > 0 ? (step.to - step.from) * windowSize / (n - 1.0f) : glm::vec2(0.0f);
        in.left = true;
        break;
    }
    case Action::Orbit:
    case Action::Pan:
        in.cursorDelta = step.pixels / n;
        in.cursor += in.cursorDelta * float(k + 1);
        in.right = step.action == Action::Orbit;
        in.middle = step.action == Action::Pan;
        break;
    case Action::Zoom: in.wheel = step.steps / n; break;
    default: break;
    }
    return in;
}

}  // namespace neumip::viewer
