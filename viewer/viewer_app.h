#pragma once
// neumip-view: a GLFW window rendering a NeuMIP material live with a mouse-controlled light and a
// Dear ImGui panel (docs/viewer.md).
#include <filesystem>
#include <vector>

#include "render/gpu_material.h"

namespace neumip::viewer {

struct ViewerOptions {
    std::vector<std::filesystem::path> materialFolders;  // searched for *.neumip, in order
    std::filesystem::path material;   // the material to open; empty: the default one
    std::filesystem::path scene;      // start from the first shot of this scene file
    int width = 1120, height = 720;   // window size without a scene (a scene's shot sets it)
    int frames = 0;                   // > 0: exit after this many rendered frames
    std::filesystem::path screenshot;        // after the last frame: the render, as neumip-capture writes it
    std::filesystem::path windowScreenshot;  // after the last frame: the whole window
    std::filesystem::path screenshotFolder = ".";  // where S writes
    bool showPanel = true;
    bool vsync = true;
    bool fullscreen = false;
    float renderScale = 1.0f;
    float interactiveScale = 1.0f / 3.0f;  // render size factor while interacting (viewer/interaction_scale.h); 1: off
    double refineBandMs = 120.0;  // a full-size refine expected to take longer is drawn in bands of about this
    bool backgroundCompile = true;    // compile new programs on a worker thread (viewer/background_compiler.h)
    std::filesystem::path inputScript;  // replay this interaction (viewer/input_script.h), print the summary, exit
    std::filesystem::path frameLog;     // with inputScript: every frame's time as CSV
    LatentPrecision latents = LatentPrecision::Half;
};

// Runs until the window closes (or `frames` frames); returns the exit status. Startup errors
// (no material, no display) throw with a message.
int runViewer(const ViewerOptions& options);

}  // namespace neumip::viewer
