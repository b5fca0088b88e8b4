// neumip-view [MATERIAL_OR_FOLDER ...]: renders a NeuMIP material live in a window with a
// mouse-controlled light and a panel (docs/viewer.md).
#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "viewer/launch_clock.h"
#include "viewer/viewer_app.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    neumip::viewer::millisecondsSinceLaunch();  // starts the fallback clock as early as possible
    CLI::App app{"Render a NeuMIP material live: left-drag moves the light, right-drag orbits, scroll zooms."};
    neumip::viewer::ViewerOptions o;
    std::vector<std::string> paths;
    std::string material, scene, screenshot, windowScreenshot, precision = "half", inputScript, frameLog;
    std::string screenshotFolder = ".";
    bool noPanel = false, noVsync = false, noBackground = false;
    app.add_option("paths", paths, "NAME.neumip folders or folders holding them (added to the picker after materials/)");
    app.add_option("--material", material, "material to open (default: materials/wool_twisted.neumip, else the first found)");
    app.add_option("--scene", scene, "start from the first shot of this scene file (docs/scene-format.md)")->check(CLI::ExistingFile);
    app.add_option("--width", o.width, "window width without a scene");
    app.add_option("--height", o.height, "window height without a scene");
    app.add_option("--frames", o.frames, "render this many frames, write the screenshots, print timings and exit");
    app.add_option("--screenshot", screenshot, "after --frames: the render as PNG (as neumip-capture writes it) and its scene JSON");
    app.add_option("--window-screenshot", windowScreenshot, "after --frames: the whole window (render and panel) as PNG");
    app.add_option("--screenshot-dir", screenshotFolder, "where the S key writes neumip-view-N.png and .json");
    app.add_option("--render-scale", o.renderScale, "render size relative to the window (1, 0.5, 0.25)")->check(CLI::Range(0.05f, 1.0f));
    app.add_option("--interactive-scale", o.interactiveScale,
                   "render size factor while dragging or scrolling (default 1/3), full size once the input stops (1: off)")
        ->check(CLI::Range(0.05f, 1.0f));
    app.add_option("--refine-band-ms", o.refineBandMs,
                   "a full-size refine expected to take longer is drawn in bands of about this many ms, one per frame")
        ->capture_default_str()->check(CLI::PositiveNumber);
    app.add_flag("--no-background-compile", noBackground, "compile new shaders on the main thread (the frame waits)");
    app.add_option("--input-script", inputScript, "replay this interaction (docs/viewer.md), print per-phase frame times, exit")
        ->check(CLI::ExistingFile);
    app.add_option("--frame-log", frameLog, "with --input-script: every frame's time as CSV");
    app.add_option("--latents", precision, "latent texture precision")->check(CLI::IsMember({"half", "float"}));
    app.add_flag("--no-panel", noPanel, "start with the panel and the light indicator hidden (H toggles)");
    app.add_flag("--no-vsync", noVsync, "do not wait for the display's refresh");
    app.add_flag("--fullscreen", o.fullscreen, "start full screen (F toggles)");
    CLI11_PARSE(app, argc, argv);

    // materials/ of the working folder, then of the source tree, so the viewer finds the shipped
    // materials from wherever it is started; then the command line's folders.
    o.materialFolders = {fs::path("materials"), fs::path(NEUMIP_SOURCE_DIR) / "materials"};
    for (const std::string& p : paths) o.materialFolders.emplace_back(p);
    if (!material.empty()) o.material = material;
    else if (scene.empty()) {
        // A material named on the command line opens first.
        for (const std::string& p : paths)
            if (fs::path(p).extension() == ".neumip") {
                o.material = p;
                break;
            }
    }
    o.scene = scene;
    o.screenshot = screenshot;
    o.windowScreenshot = windowScreenshot;
    o.screenshotFolder = screenshotFolder;
    o.showPanel = !noPanel;
    o.backgroundCompile = !noBackground;
    o.inputScript = inputScript;
    o.frameLog = frameLog;
    o.vsync = !noVsync;
    o.latents = precision == "float" ? neumip::LatentPrecision::Float : neumip::LatentPrecision::Half;
    try {
        return neumip::viewer::runViewer(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neumip-view: %s\n", e.what());
        return 1;
    }
}
