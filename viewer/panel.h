#pragma once
// The Dear ImGui panel: material picker, mesh, shading switches, debug views, timings.
#include <optional>
#include <string>

#include "material/material.h"
#include "viewer/viewer_state.h"

namespace neumip::viewer {

struct PanelInfo {
    const Material* material = nullptr;
    std::string materialError;   // last failed load (the previous material stays)
    std::string glRenderer, glVersion, backend;
    double gpuMs = 0.0;          // median GL timer query time of the material pass
    double frameMs = 0.0;        // median time between swaps
    double firstFrameMs = 0.0;   // launch -> first rendered frame on screen
    int renderWidth = 0, renderHeight = 0;
    bool compiling = false;      // this frame shows the previous image while a shader compiles
    std::string status;          // background work in flight ("compiling shader ...")
    bool reduced = false;        // the image on screen was rendered at the interactive scale
    bool background = false;     // programs compile on a worker thread
};

struct PanelActions {
    std::optional<size_t> material;  // index into state.materials to load
    bool rescan = false;
    bool reset = false;
    bool screenshot = false;
    bool vsyncChanged = false;
};

// Draws the panel (inside an ImGui frame) and applies the edits that need no GL work to `state`;
// the rest comes back as actions.
PanelActions drawPanel(ViewerState& state, const PanelInfo& info);

// The light indicator: the disk of the mouse mapping with the light's point on it, drawn in a
// corner of the window over everything else.
void drawLightIndicator(glm::vec2 disk, bool dragging);

// A centred note over the image ("compiling shader ...").
void drawNote(const std::string& text);

}  // namespace neumip::viewer
