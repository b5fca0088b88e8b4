#include "viewer/viewer_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <optional>
#include <set>
#include <string_view>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "gl/context.h"
#include "gl/platform_glfw.h"
#include "render/renderer.h"
#include "viewer/background_compiler.h"
#include "viewer/frame_log.h"
#include "viewer/gpu_timer.h"
#include "viewer/input.h"
#include "viewer/input_script.h"
#include "viewer/interaction_scale.h"
#include "viewer/launch_clock.h"
#include "viewer/light_mapping.h"
#include "viewer/material_catalog.h"
#include "viewer/material_slot.h"
#include "viewer/orbit_camera.h"
#include "viewer/panel.h"
#include "viewer/refine_cost.h"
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

// The shot with what does not change the rendered image cleared: exposure (applied by present)
// and the size (set by the frame loop). Equal strings: equal images.
std::string imageOf(Shot s) {
    s.exposure = 0.0f;
    s.width = s.height = 0;
    return s.toJson("/").dump();
}

// `want` drawn with the program of `drawn`: the fields that select the program are taken from
// the last drawn shot (also how drawFrame's error recovery undoes a switch that failed).
Shot withProgramOf(Shot want, const Shot& drawn) {
    want.mesh = drawn.mesh, want.view = drawn.view, want.latentChannel = drawn.latentChannel;
    want.camera.type = drawn.camera.type, want.light.type = drawn.light.type;
    want.offset = drawn.offset, want.shadow = drawn.shadow, want.mode = drawn.mode;
    return want;
}

// Whether the context offers `name` (GL_KHR_parallel_shader_compile, for the report).
bool hasExtension(const gl::Api& gl, std::string_view name) {
    GLint n = 0;
    gl.GetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint k = 0; k < n; ++k)
        if (name == reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, GLuint(k)))) return true;
    return false;
}

// Mesa reads MESA_SHADER_CACHE_DISABLE as a boolean (util/debug.c: "true", "1", "yes", ...).
bool mesaShaderCacheDisabled() {
    const char* v = std::getenv("MESA_SHADER_CACHE_DISABLE");
    if (!v) return false;
    const std::string_view s(v);
    return s == "1" || s == "true" || s == "TRUE" || s == "yes" || s == "y" || s == "on";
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
        // The material loads while the window and GL start (both take a while on llvmpipe).
        std::future<bool> loaded = std::async(std::launch::async, [this, material] {
            const auto loadStart = Clock::now();
            const bool ok = slot_.load(material);
            materialMs_ = msSince(loadStart);
            return ok;
        });
        // One spelling of each material path (the catalogue's), so the picker finds the current one.
        shot.material = fs::weakly_canonical(material);
        if (std::find(state_.materials.begin(), state_.materials.end(), shot.material) == state_.materials.end())
            state_.materials.push_back(shot.material);
        if (shot.light.type == Light::Type::Point) state_.lightDistance = glm::length(shot.light.position - shot.camera.target);
        state_.shot = state_.initial = shot;
        state_.renderScale = o.renderScale;
        state_.interactiveScale = o.interactiveScale;
        if (!o.inputScript.empty()) script_ = loadInputScript(o.inputScript);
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
        windowPlatform_ = platform.get();
        surface_ = platform.get();
        context_ = std::make_unique<gl::Context>(std::move(platform));
        renderer_.emplace(*context_);
        if (!loaded.get()) throw MaterialError(slot_.error());
        renderer_->setMaterial(*slot_.current(), o.latents);
        timer_ = GpuTimer(context_->api());
        initImGui();
        windowMs_ = msSince(windowStart);
        if (o.backgroundCompile && mesaShaderCacheDisabled())
            backgroundOff_ = "background compile off: Mesa's shader cache is disabled (MESA_SHADER_CACHE_DISABLE)";
        else if (!o.backgroundCompile)
            backgroundOff_ = "background compile off (--no-background-compile)";
        if (o.fullscreen) toggleFullscreen();
    }

    ~Viewer() {
        background_.reset();  // its window goes before GLFW does
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }

    int run();

private:
    void initImGui();
    InputFrame windowInput(float seconds) const;
    void applyFrameInput(const InputFrame& in);
    void applyActions(const PanelActions& a);
    void selectMaterial(const fs::path& path);
    void requestMaterial(const fs::path& path);
    void startBackground();
    void takeBackgroundResults();
    // state_.shot, or with the last drawn program while the new one compiles; none: keep the last
    // image (the old program is not at hand either).
    std::optional<Shot> shotToDraw();
    void runScriptStep(float seconds, glm::vec2 windowSize);
    void endScriptFrame(double ms, bool drew, bool reduced, bool compiled);
    bool idle() const;
    void toggleFullscreen();
    void saveKeyScreenshot();
    bool mustDraw(const Shot& shot) const;
    // false: the draw failed (message shown, last good settings restored). With `rows`, one band
    // of a frame refined band by band; the shot counts as drawn once its last row is.
    bool drawFrame(const Shot& shot, ImageRows rows = {});
    // Rows per band of a full-size refine of `shot`: the whole height when one draw fits the
    // frame budget.
    int refineBandRows(const Shot& shot) const;
    PanelInfo panelInfo(int renderWidth, int renderHeight) const;
    void report() const;

    ViewerOptions options_;
    ViewerState state_;
    MaterialSlot slot_;
    std::unique_ptr<gl::Context> context_;
    gl::Surface* surface_ = nullptr;  // the window's, owned by context_
    gl::GlfwPlatform* windowPlatform_ = nullptr;  // the same, owned by context_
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

    // Interactive scale: frames drawn while input changes the image are rendered smaller.
    InteractionScale interaction_;
    std::optional<Clock::time_point> lastInput_;
    bool reducedShown_ = false;  // the image on screen was rendered at the interactive scale
    // A full-size refine drawn band by band (docs/viewer.md, "Interactive scale"): its shot, the
    // next band's first row and the rows per band.
    std::optional<Shot> banded_;
    int bandTop_ = 0, bandRows_ = 0;
    RefineCost<ProgramKey> refineCost_;
    int lastFbWidth_ = 0, lastFbHeight_ = 0;  // a window being resized counts as input
    // Background compile: the worker warms programs (and loads materials); until then the old
    // program (and the old material) is drawn.
    std::unique_ptr<BackgroundCompiler> background_;
    std::string backgroundOff_;      // why there is no worker (shown with the compiling note)
    std::set<ProgramKey> warm_;      // programs the worker compiled (or failed: the main draw reports)
    int programJob_ = 0;             // the job warming requestedKey_; 0: none
    std::optional<ProgramKey> requestedKey_;
    int materialJob_ = 0;            // the job loading pendingMaterial_; 0: none
    fs::path pendingMaterial_;
    std::string status_;             // "compiling shader ...", shown in the panel
    RollingMedian warmDrawMs_;       // main-thread draws of programs the worker compiled
    double warmDrawWorstMs_ = 0.0, uploadWorstMs_ = 0.0;
    int warmDraws_ = 0;
    double firstFullFrameMs_ = 0.0;
    // --input-script
    std::optional<InputScript> script_;
    bool scriptStarted_ = false, scriptDone_ = false;
    size_t step_ = 0;
    int stepFrame_ = 0;
    Clock::time_point stepStart_;
    std::string phase_;
    std::vector<FrameRecord> records_;
    bool pendingThisFrame_ = false;
    double lastDrawMs_ = 0.0;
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

InputFrame Viewer::windowInput(float seconds) const {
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
    return in;
}

void Viewer::applyFrameInput(const InputFrame& in) {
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

// With the worker: the material loads and its program compiles there; the current one stays on
// screen until both are done (takeBackgroundResults).
void Viewer::requestMaterial(const fs::path& path) {
    if (!background_) return selectMaterial(path);
    pendingMaterial_ = path;
    materialJob_ = background_->submit({state_.shot, nullptr, path});
    // The material job replaces a program job still queued; the program is asked for again once
    // the material is in.
    programJob_ = 0;
    requestedKey_.reset();
}

void Viewer::startBackground() {
    if (background_ || !backgroundOff_.empty()) return;
    try {
        std::unique_ptr<gl::GlfwPlatform> p = gl::createGlfwSharedPlatform(*windowPlatform_);
        context_->makeCurrent();  // creating the window made its context current here
        background_ = std::make_unique<BackgroundCompiler>(std::move(p), options_.latents);
    } catch (const std::exception& e) {
        context_->makeCurrent();
        backgroundOff_ = fmt::format("background compile off: {}", e.what());
        std::fprintf(stderr, "neumip-view: %s\n", backgroundOff_.c_str());
    }
}

void Viewer::takeBackgroundResults() {
    if (!background_) return;
    while (std::optional<BackgroundCompiler::Result> r = background_->poll()) {
        if (r->key) warm_.insert(*r->key);
        if (r->id == programJob_) {
            // A failed compile is marked warm too: the main draw then fails with the message and
            // undoes the switch (drawFrame).
            if (!r->key && r->material == slot_.shared()) warm_.insert(renderer_->programKey(r->shot));
            programJob_ = 0;
            requestedKey_.reset();
        }
        if (r->id != materialJob_) continue;
        materialJob_ = 0;
        if (!r->material) {
            slot_.setError(r->error);
            state_.message = r->error;
            state_.messageIsError = true;
            continue;
        }
        const auto start = Clock::now();
        slot_.adopt(r->material, pendingMaterial_);
        renderer_->setMaterial(*slot_.current(), options_.latents);
        uploadWorstMs_ = std::max(uploadWorstMs_, msSince(start));
        state_.shot.material = fs::weakly_canonical(pendingMaterial_);
        state_.message = fmt::format("loaded {}", pendingMaterial_.filename().string());
        state_.messageIsError = false;
        if (!r->key) warm_.insert(renderer_->programKey(r->shot));
    }
}

std::optional<Shot> Viewer::shotToDraw() {
    const Shot& want = state_.shot;
    status_.clear();
    auto old = [&]() -> std::optional<Shot> {
        Shot s = withProgramOf(want, *drawn_);
        if (renderer_->hasProgram(s) || warm_.count(renderer_->programKey(s))) return s;
        return std::nullopt;
    };
    if (materialJob_) {
        status_ = fmt::format("loading {} ...", pendingMaterial_.filename().string());
        return drawn_ ? old() : want;
    }
    // The first frame and runs without a worker compile on this thread (with the note first).
    if (!background_ || !drawn_ || renderer_->hasProgram(want)) return want;
    const ProgramKey key = renderer_->programKey(want);
    if (warm_.count(key)) return want;
    if (requestedKey_ != key) {
        programJob_ = background_->submit({want, slot_.shared(), {}});
        requestedKey_ = key;
    }
    status_ = "compiling shader ...";
    return old();
}

bool Viewer::idle() const {
    return !materialJob_ && !programJob_ && drawn_ && !reducedShown_ && imageOf(*drawn_) == imageOf(state_.shot) &&
           (!background_ || !background_->busy());
}

void Viewer::applyActions(const PanelActions& a) {
    if (a.rescan) {
        state_.materials = findMaterials(state_.materialFolders);
        const fs::path current = fs::weakly_canonical(slot_.path());
        if (std::find(state_.materials.begin(), state_.materials.end(), current) == state_.materials.end())
            state_.materials.push_back(current);
    }
    if (a.material && *a.material < state_.materials.size()) requestMaterial(state_.materials[*a.material]);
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

// Whether the two shots render the same image (exposure only changes the display).
bool sameImage(Shot a, Shot b) {
    a.exposure = b.exposure = 0.0f;
    return a.toJson("/") == b.toJson("/");
}

bool Viewer::mustDraw(const Shot& shot) const {
    if (!drawn_ || options_.frames > 0 || state_.continuous) return true;
    // The image is redrawn when anything that changes it changed.
    return !sameImage(shot, *drawn_);
}

int Viewer::refineBandRows(const Shot& shot) const {
    // The full-size draw's cost, scaled by the pixel count from the shot's program's last draw
    // (usually at the interactive scale), else from the last draw of any program.
    const double drawnPixels = double(std::max(1, drawn_->width)) * std::max(1, drawn_->height);
    return refineCost_.bandRows(renderer_->programKey(shot), shot.width, shot.height, options_.refineBandMs,
                                renderer_->lastDraw().drawMs / drawnPixels);
}

bool Viewer::drawFrame(const Shot& shot, ImageRows rows) {
    const auto start = Clock::now();
    try {
        const bool first = !drawn_.has_value() && firstDrawMs_ == 0.0;
        const bool warmed = background_ && !renderer_->hasProgram(shot);
        timer_.begin();
        // draw() returns the time of the draw alone; the wall time here also holds the shader
        // generation and compile of a new program (the first frame's cost).
        renderer_->draw(shot, {}, rows);
        timer_.end();
        const double ms = msSince(start);
        lastDrawMs_ = ms;
        if (first) {
            firstDrawMs_ = ms;
            firstDraw_ = renderer_->lastDraw();
        } else {
            drawMs_.add(ms);
        }
        if (warmed && !first) {  // the program came from the worker's compile, via Mesa's disk cache
            warmDrawMs_.add(ms);
            warmDrawWorstMs_ = std::max(warmDrawWorstMs_, ms);
            ++warmDraws_;
        }
        if (rows.bottom < 0 || rows.bottom >= shot.height) drawn_ = shot;
        return true;
    } catch (const std::exception& e) {
        timer_.end();
        lastDrawMs_ = msSince(start);
        state_.message = e.what();
        state_.messageIsError = true;
        std::fprintf(stderr, "neumip-view: %s\n", e.what());
        if (!drawn_) throw;  // nothing good to go back to
        // Keep the user's continuous settings, undo the switch that broke the draw.
        state_.shot = withProgramOf(state_.shot, *drawn_);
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
    info.status = status_;
    info.reduced = reducedShown_;
    info.background = background_ != nullptr;
    return info;
}

// The script's frame: the step's synthetic input and, on its first frame, its panel action.
void Viewer::runScriptStep(float seconds, glm::vec2 windowSize) {
    const ScriptStep& step = script_->steps[step_];
    if (stepFrame_ == 0) {
        stepStart_ = Clock::now();
        if (step.action == ScriptStep::Action::Material) {
            const auto it = std::find_if(state_.materials.begin(), state_.materials.end(), [&](const fs::path& m) {
                return m.filename() == step.name || m.filename() == step.name + ".neumip";
            });
            if (it == state_.materials.end())
                throw InputScriptError(fmt::format("{}: step {}: no material \"{}\" in the picker", options_.inputScript.string(),
                                                   step_ + 1, step.name));
            requestMaterial(*it);
        } else if (step.action == ScriptStep::Action::Toggle) {
            bool& option = step.name == "offset" ? state_.shot.offset : state_.shot.shadow;
            option = !option;
        }
    }
    phase_ = step.phase;
    applyFrameInput(scriptInput(step, stepFrame_, windowSize, seconds));
}

// After the swap: logs the frame and moves to the next step when this one is over.
void Viewer::endScriptFrame(double ms, bool drew, bool reduced, bool compiled) {
    FrameRecord r;
    r.frame = int(records_.size());
    r.phase = phase_;
    r.ms = ms;
    r.drew = drew;
    r.reduced = reduced;
    r.compiled = compiled;
    r.pending = pendingThisFrame_;
    r.width = drew ? renderer_->targetWidth() : 0;  // the render target: a band of a refine is full size
    r.height = drew ? renderer_->targetHeight() : 0;
    r.drawMs = drew ? lastDrawMs_ : 0.0;
    r.compileMs = drew && compiled ? renderer_->lastDraw().sourceMs + renderer_->lastDraw().compileMs : 0.0;
    records_.push_back(r);
    const ScriptStep& step = script_->steps[step_];
    ++stepFrame_;
    bool over = stepFrame_ >= step.frames;
    if (step.untilIdle()) {
        over = idle();
        if (!over && msSince(stepStart_) > step.timeoutSeconds * 1e3) {
            std::fprintf(stderr, "neumip-view: step %zu (%s) not idle after %.0f s\n", step_ + 1, step.phase.c_str(), step.timeoutSeconds);
            over = true;
        }
    }
    if (!over) return;
    stepFrame_ = 0;
    if (++step_ == script_->steps.size()) scriptDone_ = true;
}

int Viewer::run() {
    int framesDrawn = 0;
    auto lastSwap = Clock::now();
    bool lastSwapDrew = false;
    while (!glfwWindowShouldClose(window_)) {
        // Nothing changes without input when the image is up to date: sleep until an event (the
        // timeout lets the panel's own timers, e.g. tooltips, run). While the worker compiles, wake
        // often enough to notice it is done, and leave it the CPU in between; a reduced image is
        // refined once the input has settled.
        const bool scripted = scriptStarted_ && !scriptDone_;
        const bool pending = materialJob_ || programJob_;
        const double sinceInput = lastInput_ ? msSince(*lastInput_) * 1e-3 : -1.0;
        double wait = idleFrames_ > 2 && options_.frames == 0 ? 0.25 : 0.0;
        if (reducedShown_) wait = std::min(wait, secondsUntilRefine(interaction_, sinceInput));
        if (pending) wait = 0.03;
        if (scripted) wait = std::min(wait, 0.03);  // scripts give no events: never sleep long
        if (wait > 0.0) glfwWaitEventsTimeout(wait);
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
        const Shot before = state_.shot;
        if (scripted) runScriptStep(seconds, {ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y});
        else applyFrameInput(windowInput(seconds));

        Shot& s = state_.shot;
        if (state_.showPanel) {
            PanelInfo info = panelInfo(s.width, s.height);
            applyActions(drawPanel(state_, info));
        }
        // Input that changed the image (a drag, a scroll, a panel slider) renders it reduced until
        // it settles; a switch of program (a toggle) does not: its new image comes later.
        const bool resized = fbWidth != lastFbWidth_ || fbHeight != lastFbHeight_;
        lastFbWidth_ = fbWidth, lastFbHeight_ = fbHeight;
        const bool active = imageOf(withProgramOf(s, before)) != imageOf(before) || (resized && drawn_);
        interaction_.scale = state_.interactiveScale;
        if (active) lastInput_ = Clock::now();
        float factor = interactionFactor(interaction_, active, lastInput_ ? msSince(*lastInput_) * 1e-3 : -1.0);
        auto sizeShot = [&](Shot& shot) {
            shot.width = std::max(1, int(std::lround(fbWidth * state_.renderScale * factor)));
            shot.height = std::max(1, int(std::lround(fbHeight * state_.renderScale * factor)));
        };
        sizeShot(s);

        takeBackgroundResults();
        std::optional<Shot> next = shotToDraw();
        // The first draw of a program the worker compiled still takes it from Mesa's disk cache on
        // this thread, and the very first frame compiles here: those frames are drawn at the
        // interactive scale, the next one refines them (not with --frames, whose screenshots are
        // of full frames).
        const bool firstOfProgram = next && !renderer_->hasProgram(*next) && (drawn_ ? background_ != nullptr : options_.frames == 0);
        if (firstOfProgram && factor == 1.0f) {
            factor = interaction_.scale;
            sizeShot(*next);
        }
        pendingThisFrame_ = materialJob_ || programJob_;
        bool drew = false, compiled = false;
        // Without the worker a new program compiles inside draw() and blocks for a moment: show
        // the last image with a note for one frame first, so the window says what it is doing.
        if (!next) {
            drawn_->exposure = s.exposure;
        } else if (const Shot& shot = *next; !renderer_->hasProgram(shot) && !background_ && !noteShown_) {
            std::string note = drawn_ ? "compiling shader ..." : "compiling shader for the first frame ...";
            if (drawn_ && !backgroundOff_.empty()) note += "\n(" + backgroundOff_ + ")";
            drawNote(note);
            noteShown_ = true;
        } else if (mustDraw(shot)) {
            compiled = !renderer_->hasProgram(shot);
            // A full-size refine that would hold the window longer than the band budget is drawn
            // one band per frame, over the upscaled reduced image (not in --frames or continuous
            // runs, which want whole frames; not flat shots, whose size is the pyramid's, not the
            // window's).
            ImageRows rows;
            if (factor == 1.0f && !compiled && drawn_ && options_.frames == 0 && !state_.continuous &&
                shot.mode == ShotMode::Mesh) {
                if (!banded_ || !sameImage(*banded_, shot)) {
                    banded_ = shot;
                    bandTop_ = 0;
                    bandRows_ = refineBandRows(shot);
                }
                if (bandRows_ < shot.height) rows = {bandTop_, std::min(shot.height, bandTop_ + bandRows_)};
            }
            if (rows.bottom < 0) banded_.reset();
            drew = drawFrame(shot, rows);
            if (drew && !compiled)  // a compiling draw's time includes the compile and JIT
                refineCost_.record(renderer_->programKey(shot), renderer_->lastDraw().drawMs, shot.width,
                                   rows.bottom < 0 ? shot.height : rows.bottom - rows.top);
            if (banded_) {
                bandTop_ = rows.bottom;
                if (!drew || bandTop_ >= shot.height) banded_.reset();
            }
            noteShown_ = false;
            if (drew) reducedShown_ = factor < 1.0f || banded_.has_value();
        } else {
            drawn_->exposure = s.exposure;  // exposure is applied by present(): no new render needed
        }
        idleFrames_ = drew || pendingThisFrame_ ? 0 : idleFrames_ + 1;
        if (state_.showPanel && s.mode == ShotMode::Mesh) {
            const glm::vec3 d = s.light.type == Light::Type::Directional ? s.light.direction : s.light.position - s.camera.target;
            drawLightIndicator(lightDirectionToDisk(d, OrbitCamera::fromCamera(s.camera).azimuth), leftDragging_);
        }
        ImGui::Render();
        renderer_->present(0, fbWidth, fbHeight, drawn_ ? drawn_->exposure : s.exposure);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        if (drew) ++framesDrawn;
        if (drew && !reducedShown_ && screenshotRequested_) {  // the full-size image, not a reduced one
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
        const double frameMs = msSince(lastSwap);
        if (!drew && noteFrameMs_ == 0.0) noteFrameMs_ = millisecondsSinceLaunch();
        if (drew && firstFrameMs_ == 0.0) firstFrameMs_ = millisecondsSinceLaunch();
        if (drew && !reducedShown_ && firstFullFrameMs_ == 0.0) firstFullFrameMs_ = millisecondsSinceLaunch();
        if (drew && lastSwapDrew) frameMs_.add(frameMs);
        lastSwap = Clock::now();
        lastSwapDrew = drew;
        while (std::optional<double> gpu = timer_.poll()) gpuMs_.add(*gpu);
        if (scripted) endScriptFrame(frameMs, drew, drew && reducedShown_, compiled);
        // The worker starts once the first frame is on screen, so its window and context cost the
        // first frame nothing; the script starts once that frame is up and nothing is pending.
        if (drawn_) startBackground();
        if (script_ && !scriptStarted_ && idle()) scriptStarted_ = true;
        if (last || scriptDone_) break;
    }
    if (script_) {
        if (!options_.frameLog.empty()) writeFrameLog(options_.frameLog, records_);
        std::printf("%s", formatSummary(summarize(records_), firstFrameMs_, firstFullFrameMs_).c_str());
        std::fflush(stdout);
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
    if (warmDraws_ > 0)
        std::fprintf(stderr,
                     "neumip-view: %d main-thread draws of programs compiled in the background: median %.1f ms, worst %.1f ms "
                     "(material upload worst %.1f ms)\n",
                     warmDraws_, warmDrawMs_.median(), warmDrawWorstMs_, uploadWorstMs_);
    if (!backgroundOff_.empty()) std::fprintf(stderr, "neumip-view: %s\n", backgroundOff_.c_str());
    std::fprintf(stderr, "neumip-view: GL_KHR_parallel_shader_compile %s, GL_ARB_parallel_shader_compile %s\n",
                 hasExtension(context_->api(), "GL_KHR_parallel_shader_compile") ? "offered" : "not offered",
                 hasExtension(context_->api(), "GL_ARB_parallel_shader_compile") ? "offered" : "not offered");
}

}  // namespace

int runViewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace neumip::viewer
