#pragma once
// Screenshots: the rendered image written exactly as neumip-capture writes a PNG, with the scene
// file that reproduces it; and the window itself (render plus panel) for documentation.
#include <filesystem>

#include "gl/context.h"
#include "imaging/image.h"
#include "scene/scene.h"

namespace neumip::viewer {

// Linear RGBA render -> display RGB (exposure, sRGB), what neumip-capture stores in a PNG.
Image displayImage(const Image& linearRgba, float exposureStops);

// The scene file written beside a screenshot `png`: STEM.json, whose shot renders `shot` to
// STEM.capture.png (a sibling, so running neumip-capture on it never overwrites the screenshot).
std::filesystem::path sceneFileOf(const std::filesystem::path& png);
std::filesystem::path captureOutputOf(const std::filesystem::path& png);

// Writes `png` from the linear render of `shot` and the scene file of sceneFileOf(png).
void saveScreenshot(const std::filesystem::path& png, const Image& linearRgba, const Shot& shot);

// The window's back buffer (what the next swap shows): RGB in [0, 1], top row first.
Image readWindow(const gl::Api& gl, int width, int height);

// STEM-N.png in `folder` with the first N >= 1 for which neither the PNG nor its scene exists.
std::filesystem::path nextScreenshotPath(const std::filesystem::path& folder, const std::string& stem);

}  // namespace neumip::viewer
