#pragma once
// What the viewer shows and how: the shot being rendered plus the settings that are not part of a
// scene file. The panel and the input handlers edit it; the frame loop renders it.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace neumip::viewer {

struct ViewerState {
    Shot shot;          // rendered each frame; width and height follow the window
    Shot initial;       // what R goes back to
    float lightDistance = 3.0f;  // point light: distance from the camera target
    float renderScale = 1.0f;    // render size / framebuffer size (1, 1/2, 1/4)
    float interactiveScale = 1.0f / 3.0f;  // factor on it while the input moves the image (1: off)
    bool vsync = true;
    bool showPanel = true;
    bool continuous = false;     // redraw every frame even when nothing changed (for timing)
    std::string objPath;         // the OBJ the mesh picker loads
    std::vector<std::filesystem::path> materialFolders;
    std::vector<std::filesystem::path> materials;
    std::string message;         // last status line (screenshot written, error)
    bool messageIsError = false;
};

}  // namespace neumip::viewer
