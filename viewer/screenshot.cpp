#include "viewer/screenshot.h"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "imaging/tonemap.h"

namespace fs = std::filesystem;

namespace neumip::viewer {

Image displayImage(const Image& linearRgba, float exposureStops) {
    const Image display = toneMap(linearRgba, exposureStops);
    Image rgb(display.width, display.height, 3);
    for (size_t p = 0; p < size_t(rgb.width) * rgb.height; ++p)
        for (int c = 0; c < 3; ++c) rgb.pixels[p * 3 + c] = display.pixels[p * display.channels + c];
    return rgb;
}

fs::path sceneFileOf(const fs::path& png) { return fs::path(png).replace_extension(".json"); }

fs::path captureOutputOf(const fs::path& png) {
    return png.parent_path() / (png.stem().string() + ".capture.png");
}

void saveScreenshot(const fs::path& png, const Image& linearRgba, const Shot& shot) {
    writeImage(png, displayImage(linearRgba, shot.exposure));
    const fs::path folder = fs::absolute(png).parent_path();
    Shot saved = shot;
    saved.name = png.stem().string();
    saved.output = fs::absolute(captureOutputOf(png));
    saved.material = fs::absolute(shot.material);
    saved.frames = 1;
    if (saved.mesh != "plane" && saved.mesh != "sphere") saved.mesh = fs::absolute(saved.mesh).string();
    const fs::path scene = sceneFileOf(png);
    std::ofstream out(scene);
    out << saved.toJson(folder).dump(2) << '\n';
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write the scene file", scene.string()));
}

Image readWindow(const gl::Api& gl, int width, int height) {
    Image rgb(width, height, 3);
    if (width <= 0 || height <= 0) return rgb;
    std::vector<unsigned char> rows(size_t(width) * height * 3);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    gl.ReadBuffer(GL_BACK);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    const size_t row = size_t(width) * 3;
    for (int y = 0; y < height; ++y)  // GL rows run bottom-up; images top-down
        for (size_t i = 0; i < row; ++i)
            rgb.pixels[size_t(height - 1 - y) * row + i] = float(rows[size_t(y) * row + i]) / 255.0f;
    return rgb;
}

fs::path nextScreenshotPath(const fs::path& folder, const std::string& stem) {
    for (int n = 1;; ++n) {
        const fs::path p = folder / fmt::format("{}-{}.png", stem, n);
        if (!fs::exists(p) && !fs::exists(sceneFileOf(p))) return p;
    }
}

}  // namespace neumip::viewer
