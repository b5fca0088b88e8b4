// neumip-report: error against run time. Renders the evaluation set (scenes/evaluation/) with
// every variant of every material, measures each image against the reference renderer and
// times the variants side by side in one process; writes report.md and results.csv
// (docs/report.md). The plot is drawn from the CSV by report/plot.py. The parts: variants.h (the
// variants as data), evaluation.h (materials, references, errors), timing_runs.h (timed frames),
// writers.h (CSV, Markdown, pictures), sphere_views.h (the sphere views).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "gl/context.h"
#include "report/evaluation.h"
#include "report/reference_cache.h"
#include "report/sphere_views.h"
#include "report/timing_runs.h"
#include "report/variants.h"
#include "report/writers.h"

using namespace neumip;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
    CLI::App app{"Error against run time of the NeuMIP renderer's variants (docs/report.md)."};
    std::vector<std::string> materialFolders;
    std::string viewsFile = "scenes/evaluation/plane_views.json", flatFile = "scenes/evaluation/flat_levels.json";
    std::string sphereFile = "scenes/evaluation/sphere_views.json";
    bool onlySphere = false;
    std::string outFolder = "report", cacheFolder = "report/cache", backend = "osmesa", timingView = "tilt45_L45";
    ReferenceSettings ref;
    ref.binary = NEUMIP_REFERENCE;
    ref.rendererCode = fs::path(NEUMIP_SOURCE_DIR) / "reference";
    int frames = 11, warmup = 2, timingSize = 512;
    bool noiseFloor = true;
    int classicRays = 4;
    std::vector<std::string> variantKeys;
    for (const VariantInfo& v : kVariants) variantKeys.push_back(v.key);
    const std::vector<std::string> allVariantKeys = variantKeys;
    app.add_option("--materials", materialFolders, "trained material folders (default: materials/*.neumip, materials/variants/*.neumip)");
    app.add_option("--variants", variantKeys, "variants to render and time (default: all; an A/B of materials needs only neumip)")
        ->check(CLI::IsMember(allVariantKeys));
    app.add_option("--classic-rays", classicRays, "rays per texel and axis when baking the classic baseline's maps")->check(CLI::Range(1, 16));
    app.add_option("--views", viewsFile, "evaluation views (plane, orthographic)")->check(CLI::ExistingFile);
    app.add_option("--sphere-views", sphereFile, "sphere views, measured where both alphas are 1 (empty: none)");
    app.add_flag("--only-sphere", onlySphere, "the sphere views alone: no plane views, levels, pictures of them or timing");
    app.add_option("--flat", flatFile, "flat direction pairs for the per-level error")->check(CLI::ExistingFile);
    app.add_option("--out", outFolder, "where report.md and results.csv go");
    app.add_option("--cache", cacheFolder, "reference render cache");
    app.add_option("--reference", ref.binary, "neumip-reference binary");
    app.add_option("--spp", ref.spp, "reference paths per pixel")->check(CLI::Range(1, 1 << 16));
    app.add_option("--bounces", ref.bounces, "reference indirect bounces (the datasets use 1)");
    app.add_option("--threads", ref.threads, "reference threads");
    app.add_flag("!--no-noise-floor", noiseFloor, "skip the second-seed reference renders");
    app.add_option("--frames", frames, "timed frames per variant (median)")->check(CLI::Range(10, 1000));
    app.add_option("--warmup", warmup, "untimed frames per variant after the first");
    app.add_option("--timing-size", timingSize, "image size of the timed frames");
    app.add_option("--timing-view", timingView, "evaluation view that is timed");
    app.add_option("--backend", backend, "GL back end")->check(CLI::IsMember({"auto", "egl", "osmesa"}));
    CLI11_PARSE(app, argc, argv);
    const auto runStart = std::chrono::steady_clock::now();
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);  // every run compiles alike

    try {
        if (materialFolders.empty()) {
            for (const char* dir : {"materials", "materials/variants"}) {
                std::vector<std::string> found;
                if (fs::is_directory(dir))
                    for (const auto& e : fs::directory_iterator(dir))
                        if (e.path().extension() == ".neumip" && fs::exists(e.path() / "material.json")) found.push_back(e.path().string());
                std::sort(found.begin(), found.end());
                materialFolders.insert(materialFolders.end(), found.begin(), found.end());
            }
        }
        if (materialFolders.empty()) throw std::runtime_error("no trained materials (materials/*.neumip)");
        ref.folder = cacheFolder;
        ReferenceCache cache(ref);
        const std::vector<Shot> views = loadScene(viewsFile), flats = loadScene(flatFile);
        if (onlySphere && sphereFile.empty()) throw std::runtime_error("--only-sphere without --sphere-views");
        const std::vector<Shot> spheres = sphereFile.empty() ? std::vector<Shot>{} : loadScene(sphereFile);
        checkSphereViews(spheres, sphereFile);

        auto context = gl::createContext(gl::parseBackend(backend));
        const std::string glName = fmt::format("{} ({}, {})", context->renderer(), context->backendName(), context->version());
        std::fprintf(stderr, "%s\n", glName.c_str());

        const auto timed = std::find_if(views.begin(), views.end(), [&](const Shot& s) { return s.name == timingView; });
        if (timed == views.end()) throw std::runtime_error("--timing-view " + timingView + ": no such view");

        const std::vector<std::unique_ptr<MaterialEntry>> materials = loadMaterials(materialFolders, *context, classicRays);
        std::vector<VariantKind> kinds;
        for (const std::string& key : variantKeys) kinds.push_back(variantKindOfKey(key));
        std::vector<Variant> variants = makeVariants(materials, kinds);
        if (variants.empty()) throw std::runtime_error("--variants: none of them applies to these materials");

        const References references = onlySphere ? References{} : renderReferences(materials, views, flats, cache, noiseFloor);
        const SphereReferences sphereReferences = renderSphereReferences(materials, spheres, cache, noiseFloor);
        std::fprintf(stderr, "references ready (%.0f s)\n", secondsSince(runStart));

        for (Variant& v : variants) {
            if (!onlySphere) {
                evaluateErrors(v, views, flats, references);
                std::fprintf(stderr, "error %s / %s: %.2f dB linear (%.0f s)\n", v.material->name.c_str(), v.name().c_str(),
                             mean(v.views).psnrLinear, secondsSince(runStart));
            }
            if (!spheres.empty()) {
                evaluateSphereViews(v, spheres, sphereReferences);
                std::fprintf(stderr, "sphere error %s / %s: %.2f dB linear, %.2f dB sRGB (%.0f s)\n", v.material->name.c_str(),
                             v.name().c_str(), mean(v.spheres).error.psnrLinear, mean(v.spheres).error.psnrSrgb, secondsSince(runStart));
            }
        }

        ReportResults results;
        results.materials = &materials;
        results.variants = &variants;
        results.views = &views;
        results.flats = &flats;
        results.references = &references;
        results.sphereViews = &spheres;
        results.sphereReferences = &sphereReferences;
        results.sphereViewsFile = sphereFile;
        results.spheresOnly = onlySphere;
        results.spherePictures = writeSpherePictures(outFolder, materials, variants, spheres, sphereReferences);
        if (!onlySphere) {
            // Per source: `tilt45_L45` lies inside the training directions, `top_l0_L12` outside.
            results.pictures = writePictures(outFolder, materials, variants, views, references, {"tilt45_L45", "top_l0_L12"});
            results.precision = comparePrecisions(variants, views, flats);

            // Timing: the chosen view at timingSize², every variant interleaved, plus the floor; then
            // what specialisation saves, on the first material with an offset module.
            results.timing = {.frames = frames, .warmup = warmup, .size = timingSize};
            results.floor = timeVariants(variants, *materials.front(), *timed, results.timing);
            const auto withOffset = std::find_if(materials.begin(), materials.end(), [](auto& m) { return m->material.offset.has_value(); });
            if (withOffset != materials.end()) {
                results.specialisationMaterial = withOffset->get();
                results.specialisation = timeSpecialisation(**withOffset, *timed, results.timing);
            }
            std::fprintf(stderr, "timing done (%.0f s)\n", secondsSince(runStart));
        }

        results.glName = glName;
        results.viewsFile = viewsFile;
        results.flatFile = flatFile;
        results.timingView = timingView;
        results.reference = ref;
        results.referencesRendered = cache.rendered();
        results.referencesReused = cache.reused();
        results.referenceSeconds = cache.renderSeconds();
        fs::create_directories(outFolder);
        writeCsv(fs::path(outFolder) / "results.csv", results);
        results.runSeconds = secondsSince(runStart);
        writeMarkdown(fs::path(outFolder) / "report.md", results);
        std::fprintf(stderr, "wrote %s/report.md and results.csv (%.0f s; %d references rendered, %d cached)\n", outFolder.c_str(),
                     results.runSeconds, cache.rendered(), cache.reused());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neumip-report: %s\n", e.what());
        return 1;
    }
    return 0;
}
