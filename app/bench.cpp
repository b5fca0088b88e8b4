// neumip-bench: ms/frame of the renderer, variants interleaved round-robin so that machine noise
// hits them alike (render/timing.h). Prints the median (and min) over the timed frames after a
// warm-up, and the first frame of each program with its parts: shader source generation, GL
// compile and link, and the first draw (which holds llvmpipe's JIT of the shader variant).
#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app/bare_network.h"
#include "gl/context.h"
#include "material/material.h"
#include "material/test_material.h"
#include "render/renderer.h"
#include "render/timing.h"

using namespace neumip;

namespace {

struct Variant {
    std::string name;
    Shot shot;
    ShaderOptions options;
    BareNetworkPass* bare = nullptr;  // set: this pass (app/bare_network.h) at the shot's size instead of the renderer
    Renderer::DrawTimes first{};  // its first frame; first.compiled: it compiled the program
    FrameSeries times{};
};

Shot planeShot(int size) {
    Shot s;
    s.mesh = "plane";
    s.width = s.height = size;
    s.uvScale = glm::vec2(4.0f);
    // Head-on, filling the frame: every pixel runs the full shader.
    s.camera.position = {0.0f, 1.2f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.fovDeg = 60.0f;
    s.light.type = Light::Type::Point;
    s.light.position = {0.5f, 1.0f, 0.3f};
    return s;
}

Shot sphereShot(int size) {
    Shot s;
    s.mesh = "sphere";
    s.width = s.height = size;
    s.uvScale = {4.0f, 2.0f};
    s.camera.position = {0.0f, 0.0f, -3.0f};
    s.light.type = Light::Type::Point;
    s.light.position = {-2.0f, 0.0f, -3.0f};
    s.light.intensity = 12.0f;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Benchmark the NeuMIP renderer (ms/frame, medians of interleaved runs)."};
    std::string backend = "osmesa", materialPath, precision = "half";
    int frames = 15, warmup = 2;
    std::vector<int> sizes{512, 1024};
    bool compareGeneral = false;
    app.add_option("--backend", backend, "osmesa, egl, glfw or auto")->check(CLI::IsMember({"auto", "egl", "osmesa", "glfw"}));
    app.add_option("--material", materialPath, "material folder (default: the shipped wool_twisted, else the test material)");
    app.add_option("--frames", frames, "timed frames per variant (median reported)")->check(CLI::PositiveNumber);
    app.add_option("--warmup", warmup, "untimed frames per variant after the first");
    app.add_option("--sizes", sizes, "image sizes");
    app.add_option("--latents", precision, "latent precision")->check(CLI::IsMember({"half", "float"}));
    app.add_flag("--general", compareGeneral, "also time the general (unspecialised) shader of each variant");
    bool warmCache = false, probes = false;
    app.add_flag("--probes", probes, "also time the bare pass with its offset under a branch no pixel takes, and with every pixel discarded");
    app.add_flag("--warm-cache", warmCache, "let Mesa's on-disk shader cache serve the first frame (default: cold JIT)");
    CLI11_PARSE(app, argc, argv);
    // The first-frame column is meant to show the llvmpipe JIT; Mesa's on-disk cache would hide it.
    if (!warmCache) setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);

    try {
        auto context = gl::createContext(gl::parseBackend(backend));
        Material material;
        if (materialPath.empty() && std::filesystem::exists("materials/wool_twisted.neumip")) materialPath = "materials/wool_twisted.neumip";
        material = materialPath.empty() ? makeTestMaterial({.resolution = 256, .levels = 8}) : loadMaterial(materialPath);
        std::printf("backend %s | %s | %s\nmaterial %s: %dx%d, %d levels, %d channels, offset %s, decoder %d MACs, offset %d MACs\n",
                    context->backendName(), context->renderer().c_str(), context->version().c_str(),
                    materialPath.empty() ? "synthetic test material" : materialPath.c_str(), material.pyramid.resolution,
                    material.pyramid.resolution, material.pyramid.levelCount(), material.pyramid.channels,
                    material.offset ? "yes" : "no", material.decoder.multiplyAdds(),
                    material.offset ? material.offset->network.multiplyAdds() : 0);
        const LatentPrecision latents = precision == "float" ? LatentPrecision::Float : LatentPrecision::Half;
        Renderer renderer(*context);
        renderer.setMaterial(material, latents);

        std::vector<Variant> variants;
        for (int size : sizes)
            for (const char* mesh : {"plane", "sphere"}) {
                const Shot base = std::string(mesh) == "plane" ? planeShot(size) : sphereShot(size);
                Shot full = base, noOffset = base, floor = base;
                noOffset.offset = false;
                floor.view = ShotView::Constant;
                variants.push_back({fmt::format("{} {}² full", mesh, size), full, {.foldSceneConstants = true}});
                if (full.mesh == "plane")  // the plane is shaded forward; the same image in two passes, for the ratio
                    variants.push_back({fmt::format("{} {}² full, two passes", mesh, size), full,
                                        {.foldSceneConstants = true, .forwardPlane = false}});
                if (compareGeneral) variants.push_back({fmt::format("{} {}² full, general shader", mesh, size), full, {.specialise = false}});
                if (material.offset)
                    variants.push_back({fmt::format("{} {}² no offset", mesh, size), noOffset, {.foldSceneConstants = true}});
                variants.push_back({fmt::format("{} {}² trivial shader", mesh, size), floor, {}});
            }
        // The floor of the networks alone, every pixel covered (compare with "plane full"), and the
        // probes of whether llvmpipe skips code no pixel runs.
        struct BareKind {
            const char* name;
            BareProbe probe;
        };
        std::vector<BareKind> bareKinds{{"bare networks", BareProbe::None}};
        if (probes && material.offset) bareKinds.push_back({"bare, offset under an untaken branch", BareProbe::OffsetUnderUntakenBranch});
        if (probes) bareKinds.push_back({"bare, every pixel discarded first", BareProbe::AllDiscarded});
        std::vector<std::unique_ptr<BareNetworkPass>> bares;
        std::vector<double> bareCompileMs;
        for (const BareKind& kind : bareKinds) {
            const auto start = std::chrono::steady_clock::now();
            bares.push_back(std::make_unique<BareNetworkPass>(context->api(), material, latents, kind.probe));
            bareCompileMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        for (int size : sizes)
            for (size_t k = 0; k < bares.size(); ++k) {
                Variant v{fmt::format("{} {}²", bareKinds[k].name, size), Shot{}, {}};
                v.shot.width = v.shot.height = size;
                v.bare = bares[k].get();
                if (size == sizes.front()) {
                    v.first.compiled = true;
                    v.first.compileMs = bareCompileMs[k];
                }
                variants.push_back(v);
            }
        std::vector<std::function<double()>> draws;
        for (Variant& v : variants) {
            if (v.bare) {
                v.first.drawMs = v.bare->draw(v.shot.width);
                for (int k = 0; k < warmup; ++k) v.bare->draw(v.shot.width);
                draws.push_back([&v] { return v.bare->draw(v.shot.width); });
                continue;
            }
            renderer.draw(v.shot, v.options);
            v.first = renderer.lastDraw();  // a miss: generation + compile and link + draw with the JIT
            for (int k = 0; k < warmup; ++k) renderer.draw(v.shot, v.options);
            draws.push_back([&renderer, &v] { return renderer.draw(v.shot, v.options); });
        }
        const std::vector<FrameSeries> series = timeInterleaved(draws, frames);
        for (size_t k = 0; k < variants.size(); ++k) variants[k].times = series[k];

        std::printf("\n%-44s %12s %9s %9s %9s %10s %10s %12s\n", "variant", "first frame", "source", "compile", "draw",
                    "median ms", "min ms", "median CPU ms");
        for (const Variant& v : variants) {
            const std::string first = v.first.compiled ? fmt::format("{:.0f} ms", v.first.totalMs()) : "(same code)";
            auto part = [&](double ms) { return v.first.compiled ? fmt::format("{:.0f}", ms) : std::string("-"); };
            std::printf("%-44s %12s %9s %9s %9s %10.2f %10.2f %12.2f\n", v.name.c_str(), first.c_str(), part(v.first.sourceMs).c_str(),
                        part(v.first.compileMs).c_str(), part(v.first.drawMs).c_str(), median(v.times.wall),
                        *std::min_element(v.times.wall.begin(), v.times.wall.end()), median(v.times.cpu));
        }
        std::printf("(%d frames each, interleaved; wall-clock ms per frame including glFinish; CPU ms: all threads\n"
                    " of the process, which other load on the machine inflates less. First frame: the first draw of\n"
                    " a program not yet compiled = shader source generation + GL compile and link of both passes +\n"
                    " the draw with glFinish, which on llvmpipe holds the JIT of the shader variant; Mesa's on-disk\n"
                    " shader cache is %s. \"(same code)\": an earlier variant compiled its program (another size\n"
                    " or the same code). \"bare networks\": one full-screen pass of only the offset fetch and network,\n"
                    " the pyramid fetch and the decoder (app/bare_network.h), every pixel covered: the floor of the\n"
                    " networks' arithmetic on this rasteriser.)\n",
                    frames, warmCache ? "on (--warm-cache)" : "off");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neumip-bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
