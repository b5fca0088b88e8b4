#include "viewer/panel.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>
#include <imgui_stdlib.h>

namespace neumip::viewer {
namespace {

const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);

void materialSection(ViewerState& state, const PanelInfo& info, PanelActions& actions) {
    const std::string current = info.material ? state.shot.material.filename().string() : "(none)";
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("rescan").x - 2.0f * style.FramePadding.x -
                            style.ItemSpacing.x);
    if (ImGui::BeginCombo("##material", current.c_str())) {
        for (size_t k = 0; k < state.materials.size(); ++k) {
            const std::string name = state.materials[k].filename().string();
            const bool selected = state.materials[k] == state.shot.material;
            if (ImGui::Selectable(name.c_str(), selected)) actions.material = k;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", state.materials[k].string().c_str());
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("rescan")) actions.rescan = true;
    if (info.material) {
        const Material& m = *info.material;
        ImGui::TextDisabled("%d² texels, %d levels, %d channels%s", m.pyramid.resolution, m.pyramid.levelCount(),
                            m.pyramid.channels, m.offset ? ", offset" : "");
    }
    if (!info.status.empty()) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "%s", info.status.c_str());
    if (!info.materialError.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(kErrorColour, "%s", info.materialError.c_str());
        ImGui::PopTextWrapPos();
    }
}

void meshSection(ViewerState& state, const PanelInfo& info) {
    Shot& s = state.shot;
    if (s.mode == ShotMode::Flat) {
        const float top = info.material ? float(info.material->pyramid.levelCount() - 1) : 0.0f;
        ImGui::TextDisabled("flat mode (texture space): the mouse sets wi");
        ImGui::SliderFloat("level", &s.level, 0.0f, top, "%.2f");
        return;
    }
    const bool isObj = s.mesh != "plane" && s.mesh != "sphere";
    if (ImGui::RadioButton("plane", s.mesh == "plane")) s.mesh = "plane";
    ImGui::SameLine();
    if (ImGui::RadioButton("sphere", s.mesh == "sphere")) s.mesh = "sphere";
    ImGui::SameLine();
    ImGui::RadioButton("OBJ", isObj);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.65f);
    ImGui::InputTextWithHint("##obj", "path/to/mesh.obj", &state.objPath);
    ImGui::SameLine();
    if (ImGui::Button("load OBJ") && !state.objPath.empty()) s.mesh = state.objPath;
    ImGui::DragFloat2("uv scale", &s.uvScale.x, 0.05f, 0.01f, 256.0f, "%.2f");
}

void lightSection(ViewerState& state) {
    Light& l = state.shot.light;
    int type = l.type == Light::Type::Point ? 1 : 0;
    if (ImGui::Combo("light", &type, "directional\0point\0")) {
        // The direction is kept when the type changes: a point light sits at lightDistance along it.
        const glm::vec3 target = state.shot.camera.target;
        if (type == 1 && l.type == Light::Type::Directional) {
            l.position = target + state.lightDistance * l.direction;
        } else if (type == 0 && l.type == Light::Type::Point) {
            const glm::vec3 d = l.position - target;
            if (glm::length(d) > 0.0f) l.direction = glm::normalize(d);
        }
        l.type = type == 1 ? Light::Type::Point : Light::Type::Directional;
    }
    ImGui::SliderFloat("intensity", &l.intensity, 0.01f, 100.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
    if (l.type == Light::Type::Point) {
        const glm::vec3 target = state.shot.camera.target;
        const glm::vec3 d = l.position - target;
        if (ImGui::SliderFloat("distance", &state.lightDistance, 0.5f, 50.0f, "%.2f", ImGuiSliderFlags_Logarithmic) &&
            glm::length(d) > 0.0f)
            l.position = target + state.lightDistance * glm::normalize(d);
        ImGui::TextDisabled("position (%.2f, %.2f, %.2f)", l.position.x, l.position.y, l.position.z);
    } else {
        ImGui::TextDisabled("direction (%.2f, %.2f, %.2f)", l.direction.x, l.direction.y, l.direction.z);
    }
}

void shadingSection(ViewerState& state, const PanelInfo& info) {
    Shot& s = state.shot;
    ImGui::SliderFloat("exposure", &s.exposure, -8.0f, 8.0f, "%.2f stops");
    const bool hasOffset = info.material && info.material->offset;
    if (!hasOffset) ImGui::BeginDisabled();
    ImGui::Checkbox("neural offset", &s.offset);
    if (!hasOffset) {
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::TextDisabled("(none in this material)");
    }
    ImGui::Checkbox("shadow head", &s.shadow);
    int view = int(s.view);
    ImGui::RadioButton("radiance", &view, int(ShotView::Radiance));
    ImGui::SameLine();
    ImGui::RadioButton("level", &view, int(ShotView::Level));
    ImGui::SameLine();
    ImGui::RadioButton("offset u'-u", &view, int(ShotView::Offset));
    ImGui::SameLine();
    ImGui::RadioButton("latent", &view, int(ShotView::Latent));
    s.view = ShotView(view);
    if (s.view == ShotView::Latent && info.material)
        ImGui::SliderInt("channel", &s.latentChannel, 0, info.material->pyramid.channels - 1);
}

void cameraSection(ViewerState& state, PanelActions& actions) {
    Camera& c = state.shot.camera;
    int type = c.type == Camera::Type::Orthographic ? 1 : 0;
    if (ImGui::Combo("camera", &type, "perspective\0orthographic\0"))
        c.type = type == 1 ? Camera::Type::Orthographic : Camera::Type::Perspective;
    if (c.type == Camera::Type::Perspective) ImGui::SliderFloat("fov", &c.fovDeg, 5.0f, 120.0f, "%.1f deg");
    else ImGui::SliderFloat("extent", &c.extent, 0.01f, 100.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
    int scale = state.renderScale >= 1.0f ? 0 : state.renderScale >= 0.5f ? 1 : 2;
    if (ImGui::Combo("render size", &scale, "window\0half\0quarter\0")) state.renderScale = scale == 0 ? 1.0f : scale == 1 ? 0.5f : 0.25f;
    int moving = state.interactiveScale >= 1.0f ? 0 : state.interactiveScale >= 0.5f ? 1 : state.interactiveScale >= 0.33f ? 2 : 3;
    if (ImGui::Combo("while moving", &moving, "full size\0half\0third\0quarter\0"))
        state.interactiveScale = moving == 0 ? 1.0f : moving == 1 ? 0.5f : moving == 2 ? 1.0f / 3.0f : 0.25f;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("render size while dragging or scrolling; full size once the input stops");
    if (ImGui::Checkbox("vsync", &state.vsync)) actions.vsyncChanged = true;
    ImGui::SameLine();
    ImGui::Checkbox("redraw every frame", &state.continuous);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("otherwise the material is drawn only when something changed");
    if (ImGui::Button("reset (R)")) actions.reset = true;
    ImGui::SameLine();
    if (ImGui::Button("screenshot (S)")) actions.screenshot = true;
}

void statsSection(const PanelInfo& info) {
    ImGui::Text("material pass %.2f ms (GL timer query)", info.gpuMs);
    ImGui::Text("%.2f ms/frame, %.1f fps", info.frameMs, info.frameMs > 0.0 ? 1000.0 / info.frameMs : 0.0);
    ImGui::Text("first frame %.0f ms after launch", info.firstFrameMs);
    ImGui::Text("render %dx%d%s", info.renderWidth, info.renderHeight, info.reduced ? " (reduced while moving)" : "");
    ImGui::TextDisabled("shaders compile %s", info.background ? "in the background" : "on the main thread");
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s | %s | %s", info.backend.c_str(), info.glRenderer.c_str(), info.glVersion.c_str());
    ImGui::PopTextWrapPos();
}

}  // namespace

PanelActions drawPanel(ViewerState& state, const PanelInfo& info) {
    PanelActions actions;
    const float scale = ImGui::GetIO().FontGlobalScale * ImGui::GetFontSize() / 13.0f;
    ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(350.0f * scale, 0.0f), ImGuiCond_FirstUseEver);
    ImGui::Begin("neumip-view");
    materialSection(state, info, actions);
    if (ImGui::CollapsingHeader("mesh", ImGuiTreeNodeFlags_DefaultOpen)) meshSection(state, info);
    if (ImGui::CollapsingHeader("light", ImGuiTreeNodeFlags_DefaultOpen)) lightSection(state);
    if (ImGui::CollapsingHeader("shading and views", ImGuiTreeNodeFlags_DefaultOpen)) shadingSection(state, info);
    if (ImGui::CollapsingHeader("camera and display", ImGuiTreeNodeFlags_DefaultOpen)) cameraSection(state, actions);
    if (ImGui::CollapsingHeader("timings", ImGuiTreeNodeFlags_DefaultOpen)) statsSection(info);
    if (!state.message.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        if (state.messageIsError) ImGui::TextColored(kErrorColour, "%s", state.message.c_str());
        else ImGui::TextUnformatted(state.message.c_str());
        ImGui::PopTextWrapPos();
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("left-drag: light (screen up = away from the camera), right-drag: orbit, scroll: zoom, "
                       "middle-drag or arrows: pan. Keys: S screenshot, R reset, F full screen, H panel, Esc quit.");
    ImGui::PopStyleColor();
    ImGui::End();
    return actions;
}

void drawLightIndicator(glm::vec2 disk, bool dragging) {
    const ImGuiIO& io = ImGui::GetIO();
    const float radius = 40.0f * ImGui::GetFontSize() / 13.0f;
    const ImVec2 centre(io.DisplaySize.x - radius - 14.0f, io.DisplaySize.y - radius - 14.0f);
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    draw->AddCircleFilled(centre, radius, IM_COL32(20, 20, 20, 160), 48);
    draw->AddCircle(centre, radius, IM_COL32(200, 200, 200, 220), 48, 1.5f);
    draw->AddCircle(centre, radius * std::sin(float(M_PI) / 4.0f), IM_COL32(120, 120, 120, 160), 48, 1.0f);  // 45° elevation
    draw->AddLine(ImVec2(centre.x - radius, centre.y), ImVec2(centre.x + radius, centre.y), IM_COL32(120, 120, 120, 160));
    draw->AddLine(ImVec2(centre.x, centre.y - radius), ImVec2(centre.x, centre.y + radius), IM_COL32(120, 120, 120, 160));
    const ImVec2 dot(centre.x + disk.x * radius, centre.y - disk.y * radius);
    draw->AddCircleFilled(dot, dragging ? 6.0f : 4.5f, IM_COL32(255, 220, 80, 255), 16);
    const char* label = "light";
    draw->AddText(ImVec2(centre.x - 0.5f * ImGui::CalcTextSize(label).x, centre.y - radius - ImGui::GetFontSize() - 2.0f),
                  IM_COL32(220, 220, 220, 255), label);
}

void drawNote(const std::string& text) {
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const ImVec2 at(0.5f * (io.DisplaySize.x - size.x), 0.5f * (io.DisplaySize.y - size.y));
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    draw->AddRectFilled(ImVec2(at.x - 10, at.y - 8), ImVec2(at.x + size.x + 10, at.y + size.y + 8), IM_COL32(0, 0, 0, 200), 4.0f);
    draw->AddText(at, IM_COL32(255, 255, 255, 255), text.c_str());
}

}  // namespace neumip::viewer
