#include "viewer/viewer_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "gl/context.h"
#include "gl/platform_glfw.h"
#include "render/renderer.h"
#include "viewer/gpu_timer.h"
#include "viewer/input.h"
#include "viewer/launch_clock.h"
#include "viewer/light_mapping.h"
#include "viewer/material_catalog.h"
#include "viewer/material_slot.h"
#include "viewer/orbit_camera.h"
#include "viewer/panel.h"
#include "viewer/rolling_median.h"
#include "viewer/screenshot.h"
#include "viewer/viewer_state.h"

namespace fs = std::filesystem;

namespace neumip::viewer {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The view without a scene file: the sphere, small enough to clear the panel, lit from the upper
// left front.
Shot defaultShot(int width, int height) {
    Shot s;
    s.name = "neumip-view";
    s.mesh = "sphere";
    s.width = width;
    s.height = height;
    s.uvScale = {4.0f, 2.0f};  // the sphere's u runs round the equator (2π), v pole to pole (π): square periods
    s.camera.position = {0.0f, 1.1f, 3.6f};
    s.light.direction = glm::normalize(glm::vec3(-0.4f, 0.8f, 0.45f));
    return s;
}

class Viewer {
public:
    explicit Viewer(const ViewerOptions& o) : options_(o) {
        startMs_ = millisecondsSinceLaunch();
        state_.materialFolders = o.materialFolders;
        state_.materials = findMaterials(o.materialFolders);
        Shot shot = defaultShot(o.width, o.height);
        if (!o.scene.empty()) {
            const std::vector<Shot> shots = loadScene(o.scene);
            if (shots.empty()) throw SceneError(fmt::format("{}: no shots", o.scene.string()));
            shot = shots.front();
        }
        fs::path material = !o.material.empty() ? o.material
                            : !o.scene.empty()  ? shot.material
                                                : defaultMaterial(state_.materials, o.materialFolders);
        const auto loadStart = Clock::now();
        if (!slot_.load(material)) throw MaterialError(slot_.error());
        materialMs_ = msSince(loadStart);
        // One spelling of each material path (the catalogue's), so the picker finds the current one.
        shot.material = fs::weakly_canonical(material);
        if (std::find(state_.materials.begin(), state_.materials.end(), shot.material) == state_.materials.end())
            state_.materials.push_back(shot.material);
        if (shot.light.type == Light::Type::Point) state_.lightDistance = glm::length(shot.light.position - shot.camera.target);
        state_.shot = state_.initial = shot;
        state_.renderScale = o.renderScale;
        state_.vsync = o.vsync;
        state_.showPanel = o.showPanel;

        const auto windowStart = Clock::now();
        gl::PlatformOptions p;
        p.window = true;
        p.width = shot.width;
        p.height = shot.height;
        p.vsync = o.vsync;
        p.title = "neumip-view";
        std::unique_ptr<gl::GlfwPlatform> platform = gl::createGlfwWindowPlatform(p);
        window_ = platform->window();  // for input and the panel; drawing goes through surface_
        surface_ = platform.get();
        context_ = std::make_unique<gl::Context>(std::move(platform));
        renderer_.emplace(*context_);
        renderer_->setMaterial(*slot_.current(), o.latents);
        timer_ = GpuTimer(context_->api());
        initImGui();
        windowMs_ = msSince(windowStart);
        if (o.fullscreen) toggleFullscreen();
    }

    ~Viewer() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }

    int run();

private:
    void initImGui();
    void handleInput(float seconds);
    void applyActions(const PanelActions& a);
    void selectMaterial(const fs::path& path);
    void toggleFullscreen();
    void saveKeyScreenshot();
    bool mustDraw() const;
    bool drawFrame();  // false: the draw failed (message shown, last good settings restored)
    PanelInfo panelInfo(int renderWidth, int renderHeight) const;
    void report() const;

    ViewerOptions options_;
    ViewerState state_;
    MaterialSlot slot_;
    std::unique_ptr<gl::Context> context_;
    gl::Surface* surface_ = nullptr;  // the window's, owned by context_
    GLFWwindow* window_ = nullptr;
    std::optional<Renderer> renderer_;  // made once context_ exists
    GpuTimer timer_;
    std::optional<Shot> drawn_;                 // the shot of the image in the render target
    bool noteShown_ = false;
    int idleFrames_ = 0;
    bool screenshotRequested_ = false;
    bool leftDragging_ = false;
    RollingMedian gpuMs_, frameMs_, drawMs_;
    Renderer::DrawTimes firstDraw_;  // the parts of the first draw
    double startMs_ = 0, materialMs_ = 0, windowMs_ = 0, firstDrawMs_ = 0, firstFrameMs_ = 0, noteFrameMs_ = 0;
    int windowedPos_[2] = {0, 0}, windowedSize_[2] = {0, 0};
};

void Viewer::initImGui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the working folder
    float xscale = 1.0f, yscale = 1.0f;
    glfwGetWindowContentScale(window_, &xscale, &yscale);
    const float scale = std::max(1.0f, std::max(xscale, yscale));  // high-DPI screens: larger text
    ImFontConfig font;
    font.SizePixels = std::round(13.0f * scale);
    io.Fonts->AddFontDefault(&font);
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(scale);
    ImGui::GetStyle().Alpha = 0.92f;
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

void Viewer::handleInput(float seconds) {
    const ImGuiIO& io = ImGui::GetIO();
    InputFrame in;
    in.windowSize = {io.DisplaySize.x, io.DisplaySize.y};
    in.cursor = {io.MousePos.x, io.MousePos.y};
    in.cursorValid = ImGui::IsMousePosValid();
    in.cursorDelta = {io.MouseDelta.x, io.MouseDelta.y};
    in.left = ImGui::IsMouseDown(ImGuiMouseButton_Left);
    in.right = ImGui::IsMouseDown(ImGuiMouseButton_Right);
    in.middle = ImGui::IsMouseDown(ImGuiMouseButton_Middle);
    in.wheel = io.MouseWheel;
    in.uiWantsMouse = io.WantCaptureMouse;
    in.uiWantsKeyboard = io.WantCaptureKeyboard;
    // The GLFW back end of Dear ImGui 1.86 keeps GLFW key codes in io.KeysDown.
    in.keyScreenshot = ImGui::IsKeyPressed(GLFW_KEY_S, false);
    in.keyReset = ImGui::IsKeyPressed(GLFW_KEY_R, false);
    in.keyFullscreen = ImGui::IsKeyPressed(GLFW_KEY_F, false);
    in.keyPanel = ImGui::IsKeyPressed(GLFW_KEY_H, false);
    in.keyQuit = ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false);
    in.keyPan = {float(ImGui::IsKeyDown(GLFW_KEY_RIGHT)) - float(ImGui::IsKeyDown(GLFW_KEY_LEFT)),
                 float(ImGui::IsKeyDown(GLFW_KEY_UP)) - float(ImGui::IsKeyDown(GLFW_KEY_DOWN))};
    in.seconds = seconds;
    const InputActions a = applyInput(state_, in);
    leftDragging_ = a.draggingLight;
    if (a.screenshot) screenshotRequested_ = true;
    if (a.fullscreen) toggleFullscreen();
    if (a.quit) glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Viewer::selectMaterial(const fs::path& path) {
    if (slot_.load(path)) {
        renderer_->setMaterial(*slot_.current(), options_.latents);
        state_.shot.material = fs::weakly_canonical(path);
        state_.message = fmt::format("loaded {}", path.filename().string());
        state_.messageIsError = false;
    }
}

void Viewer::applyActions(const PanelActions& a) {
    if (a.rescan) {
        state_.materials = findMaterials(state_.materialFolders);
        const fs::path current = fs::weakly_canonical(slot_.path());
        if (std::find(state_.materials.begin(), state_.materials.end(), current) == state_.materials.end())
            state_.materials.push_back(current);
    }
    if (a.material && *a.material < state_.materials.size()) selectMaterial(state_.materials[*a.material]);
    if (a.reset) resetView(state_);
    if (a.vsyncChanged) surface_->setVsync(state_.vsync);
    if (a.screenshot) screenshotRequested_ = true;
}

void Viewer::toggleFullscreen() {
    if (glfwGetWindowMonitor(window_)) {
        glfwSetWindowMonitor(window_, nullptr, windowedPos_[0], windowedPos_[1], windowedSize_[0], windowedSize_[1], 0);
        return;
    }
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    if (!monitor) return;
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    glfwGetWindowPos(window_, &windowedPos_[0], &windowedPos_[1]);
    glfwGetWindowSize(window_, &windowedSize_[0], &windowedSize_[1]);
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
    surface_->setVsync(state_.vsync);
}

void Viewer::saveKeyScreenshot() {
    if (!drawn_) return;
    try {
        const fs::path png = nextScreenshotPath(options_.screenshotFolder, "neumip-view");
        saveScreenshot(png, renderer_->readback(), *drawn_);
        state_.message = fmt::format("saved {} and {}", png.string(), sceneFileOf(png).filename().string());
        state_.messageIsError = false;
    } catch (const std::exception& e) {
        state_.message = fmt::format("screenshot failed: {}", e.what());
        state_.messageIsError = true;
    }
    std::fprintf(stderr, "neumip-view: %s\n", state_.message.c_str());
}

bool Viewer::mustDraw() const {
    if (!drawn_ || options_.frames > 0 || state_.continuous) return true;
    // The image is redrawn when anything that changes it changed; exposure only changes the display.
    Shot a = state_.shot, b = *drawn_;
    a.exposure = b.exposure = 0.0f;
    return a.toJson("/") != b.toJson("/");
}

bool Viewer::drawFrame() {
    try {
        const bool first = !drawn_.has_value() && firstDrawMs_ == 0.0;
        const auto start = Clock::now();
        timer_.begin();
        // draw() returns the time of the draw alone; the wall time here also holds the shader
        // generation and compile of a new program (the first frame's cost).
        renderer_->draw(state_.shot);
        timer_.end();
        const double ms = msSince(start);
        if (first) {
            firstDrawMs_ = ms;
            firstDraw_ = renderer_->lastDraw();
        } else {
            drawMs_.add(ms);
        }
        drawn_ = state_.shot;
        return true;
    } catch (const std::exception& e) {
        timer_.end();
        state_.message = e.what();
        state_.messageIsError = true;
        std::fprintf(stderr, "neumip-view: %s\n", e.what());
        if (!drawn_) throw;  // nothing good to go back to
        // Keep the user's continuous settings, undo the switch that broke the draw.
        const Shot& good = *drawn_;
        Shot& s = state_.shot;
        s.mesh = good.mesh, s.view = good.view, s.latentChannel = good.latentChannel;
        s.camera.type = good.camera.type, s.light.type = good.light.type;
        s.offset = good.offset, s.shadow = good.shadow, s.mode = good.mode;
        return false;
    }
}

PanelInfo Viewer::panelInfo(int renderWidth, int renderHeight) const {
    PanelInfo info;
    info.material = slot_.current();
    info.materialError = slot_.error();
    info.glRenderer = context_->renderer();
    info.glVersion = context_->version();
    info.backend = context_->backendName();
    info.gpuMs = gpuMs_.median();
    info.frameMs = frameMs_.median();
    info.firstFrameMs = firstFrameMs_;
    info.renderWidth = renderWidth;
    info.renderHeight = renderHeight;
    return info;
}

int Viewer::run() {
    int framesDrawn = 0;
    auto lastSwap = Clock::now();
    bool lastSwapDrew = false;
    while (!glfwWindowShouldClose(window_)) {
        // Nothing changes without input when the image is up to date: sleep until an event (the
        // timeout lets the panel's own timers, e.g. tooltips, run).
        if (idleFrames_ > 2 && options_.frames == 0) glfwWaitEventsTimeout(0.25);
        else glfwPollEvents();
        const auto [fbWidth, fbHeight] = surface_->framebufferSize();
        if (fbWidth <= 0 || fbHeight <= 0) {  // minimised: nothing to draw, sleep until something happens
            glfwWaitEvents();
            continue;
        }
        const float seconds = std::min(0.1f, float(msSince(lastSwap) * 1e-3));
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        handleInput(seconds);

        Shot& s = state_.shot;
        s.width = std::max(1, int(std::lround(fbWidth * state_.renderScale)));
        s.height = std::max(1, int(std::lround(fbHeight * state_.renderScale)));
        if (state_.showPanel) applyActions(drawPanel(state_, panelInfo(s.width, s.height)));

        bool drew = false;
        // A new program compiles inside draw() and blocks for a moment: show the last image with a
        // note for one frame first, so the window says what it is doing.
        if (!renderer_->hasProgram(s) && !noteShown_) {
            drawNote(drawn_ ? "compiling shader ..." : "compiling shader for the first frame ...");
            noteShown_ = true;
        } else if (mustDraw()) {
            drew = drawFrame();
            noteShown_ = false;
        } else {
            drawn_->exposure = s.exposure;  // exposure is applied by present(): no new render needed
        }
        idleFrames_ = drew ? 0 : idleFrames_ + 1;
        if (state_.showPanel && s.mode == ShotMode::Mesh) {
            const glm::vec3 d = s.light.type == Light::Type::Directional ? s.light.direction : s.light.position - s.camera.target;
            drawLightIndicator(lightDirectionToDisk(d, OrbitCamera::fromCamera(s.camera).azimuth), leftDragging_);
        }
        ImGui::Render();
        renderer_->present(0, fbWidth, fbHeight, drawn_ ? drawn_->exposure : s.exposure);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        if (drew) ++framesDrawn;
        if (drew && screenshotRequested_) {
            saveKeyScreenshot();
            screenshotRequested_ = false;
        }
        const bool last = options_.frames > 0 && framesDrawn >= options_.frames;
        if (last) {
            if (!options_.screenshot.empty()) saveScreenshot(options_.screenshot, renderer_->readback(), *drawn_);
            if (!options_.windowScreenshot.empty())
                writeImage(options_.windowScreenshot, readWindow(context_->api(), fbWidth, fbHeight));
        }
        surface_->present();
        if (!drew && noteFrameMs_ == 0.0) noteFrameMs_ = millisecondsSinceLaunch();
        if (drew && firstFrameMs_ == 0.0) firstFrameMs_ = millisecondsSinceLaunch();
        if (drew && lastSwapDrew) frameMs_.add(msSince(lastSwap));
        lastSwap = Clock::now();
        lastSwapDrew = drew;
        while (std::optional<double> gpu = timer_.poll()) gpuMs_.add(*gpu);
        if (last) break;
    }
    report();
    return 0;
}

void Viewer::report() const {
    std::fprintf(stderr,
                 "neumip-view: %s, %s, %s\n"
                 "neumip-view: first frame %.0f ms after launch (process start to viewer %.0f ms, material load %.0f ms, "
                 "window, GL and panel set-up %.0f ms, window with the compiling note at %.0f ms, first draw with "
                 "shader generation and compile %.0f ms: source %.0f ms, compile and link %.0f ms, draw with the JIT %.0f ms)\n"
                 "neumip-view: median of the last %zu frames: material pass %.2f ms (GL timer query), draw %.2f ms "
                 "(wall, with glFinish), %.2f ms between frames\n",
                 context_->backendName(), context_->renderer().c_str(), context_->version().c_str(), firstFrameMs_,
                 startMs_, materialMs_, windowMs_, noteFrameMs_, firstDrawMs_, firstDraw_.sourceMs,
                 firstDraw_.compileMs, firstDraw_.drawMs, gpuMs_.size(), gpuMs_.median(), drawMs_.median(), frameMs_.median());
}

}  // namespace

int runViewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace neumip::viewer
