#pragma once
// A float image in memory and its file IO (OpenImageIO). Rows are stored top row first, as in
// the files; see docs/conventions.md for how texture-space images map to (u, v).
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace neumip {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> pixels;  // width * height * channels, row-major, top row first
    // Names of the channels as the file has them (read), or to give them (write; empty: the
    // writer's defaults R, G, B, A, ...). OpenEXR keeps channels in alphabetical order of name.
    std::vector<std::string> channelNames;

    Image() = default;
    Image(int w, int h, int c, float fill = 0.0f) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, fill) {}
    float& at(int x, int y, int c) { return pixels[(size_t(y) * width + x) * channels + c]; }
    float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
};

struct ImageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Reads any format OpenImageIO knows, converted to float. Throws ImageError naming the file.
Image readImage(const std::filesystem::path& file);
// Writes by extension. ".exr" stores float (or half with `half = true`); 8-bit formats
// store the values as given, clamped to [0, 1] (tone map first, see tonemap.h).
void writeImage(const std::filesystem::path& file, const Image& image, bool half = false);

}  // namespace neumip
