// neumip-capture SCENE.json: renders every shot of a scene script headless and writes PNG
// (sRGB 8-bit, exposure applied) or EXR (linear float RGBA) files; prints per shot the first
// frame's ms (shader source generation + compile + draw, Renderer::lastDraw(); a program already
// in the cache compiles nothing) and the median ms/frame of the timed frames after it.
#include <cstdio>
#include <map>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "gl/context.h"
#include "imaging/tonemap.h"
#include "material/material.h"
#include "render/renderer.h"
#include "render/timing.h"
#include "scene/scene.h"

using namespace neumip;

namespace {

void writeShot(const Shot& shot, const Image& rgba) {
    if (shot.output.extension() == ".exr") {
        writeImage(shot.output, rgba);
        return;
    }
    const Image display = toneMap(rgba, shot.exposure);
    Image rgb(display.width, display.height, 3);
    for (size_t p = 0; p < size_t(rgb.width) * rgb.height; ++p)
        for (int c = 0; c < 3; ++c) rgb.pixels[p * 3 + c] = display.pixels[p * 4 + c];
    writeImage(shot.output, rgb);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Render the shots of a NeuMIP scene script headless (docs/scene-format.md)."};
    std::vector<std::string> scenes;
    std::string backend = "auto", precision = "half";
    int frames = 0;
    bool general = false;
    app.add_option("scene", scenes, "scene script(s)")->required()->check(CLI::ExistingFile);
    app.add_option("--backend", backend, "auto, egl, osmesa or glfw")->check(CLI::IsMember({"auto", "egl", "osmesa", "glfw"}));
    app.add_option("--frames", frames, "timed frames per shot after the first (overrides the scene's \"frames\")");
    app.add_option("--latents", precision, "latent texture precision")->check(CLI::IsMember({"half", "float"}));
    app.add_flag("--general", general, "use the general shader instead of one specialised to each shot");
    CLI11_PARSE(app, argc, argv);

    try {
        std::vector<Shot> shots;
        for (const std::string& s : scenes) {
            std::vector<Shot> more = loadScene(s);
            shots.insert(shots.end(), more.begin(), more.end());
        }
        for (const Shot& shot : shots)
            if (shot.output.empty()) throw SceneError(fmt::format("shot \"{}\": \"output\" is required for capture", shot.name));

        auto context = gl::createContext(gl::parseBackend(backend));
        std::fprintf(stderr, "%s: %s, %s\n", context->backendName(), context->renderer().c_str(), context->version().c_str());
        Renderer renderer(*context);
        std::map<std::string, Material> materials;
        const LatentPrecision latents = precision == "float" ? LatentPrecision::Float : LatentPrecision::Half;
        const ShaderOptions options{.specialise = !general, .foldSceneConstants = !general};

        std::printf("%-28s %9s %10s %10s\n", "shot", "size", "first ms", "median ms");
        int failed = 0;
        for (const Shot& shot : shots) {
            // A shot that fails (a material that does not load, say) is reported and the others
            // still render: one bad line in a long script loses nothing else.
            try {
                const std::string key = shot.material.lexically_normal().string();
                auto it = materials.find(key);
                if (it == materials.end()) it = materials.emplace(key, loadMaterial(shot.material)).first;
                if (renderer.material() != &it->second) renderer.setMaterial(it->second, latents);

                renderer.draw(shot, options);
                const double first = renderer.lastDraw().totalMs();  // source generation + compile + draw (JIT)
                std::vector<double> times;
                const int n = frames > 0 ? frames : shot.frames;
                for (int k = 0; k < n; ++k) times.push_back(renderer.draw(shot, options));
                writeShot(shot, renderer.readback());
                std::printf("%-28s %4dx%-4d %10.1f %10.2f\n", shot.name.c_str(), renderer.targetWidth(),
                            renderer.targetHeight(), first, median(times));
            } catch (const std::exception& e) {
                std::fprintf(stderr, "neumip-capture: shot \"%s\": %s\n", shot.name.c_str(), e.what());
                ++failed;
            }
            std::fflush(stdout);
        }
        if (failed) {
            std::fprintf(stderr, "neumip-capture: %d of %zu shots failed\n", failed, shots.size());
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neumip-capture: %s\n", e.what());
        return 1;
    }
    return 0;
}
