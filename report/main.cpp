// neumip-report: error against run time. Renders the evaluation set (scenes/evaluation/) with
// every variant of every material, measures each image against the reference renderer and
// times the variants side by side in one process; writes report.md and results.csv
// (docs/report.md). The plot is drawn from the CSV by report/plot.py.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "classic/classic_bake.h"
#include "gl/context.h"
#include "imaging/metrics.h"
#include "imaging/periodic_blur.h"
#include "imaging/tonemap.h"
#include "material/material.h"
#include "reference/scene_render.h"
#include "render/renderer.h"
#include "report/error_measures.h"
#include "report/reference_cache.h"
#include "report/shot_level.h"

using namespace neumip;
namespace fs = std::filesystem;

namespace {

struct MaterialEntry {
    std::string name;
    fs::path folder;
    Material material;
    std::string panel;  // the material source's stem: materials from one source share a panel
    bool sizeVariant = false;  // from materials/variants/: in the variant table and plot only
    std::unique_ptr<Renderer> half, full;
    // The classic baseline baked from the source, held by the panel's first material.
    std::unique_ptr<ClassicMaterial> classic;
    std::unique_ptr<Renderer> classicRenderer;
};

struct Variant {
    MaterialEntry* material = nullptr;  // null: the trivial-shader floor
    std::string name;
    Renderer* renderer = nullptr;
    ShaderOptions options;
    bool offset = true;
    std::vector<ErrorMeasures> views;   // per evaluation view
    std::vector<ErrorMeasures> levels;  // per pyramid level, mean over the flat direction pairs
    std::vector<Image> images;          // the view renders (kept for half vs float)
    std::vector<std::vector<Image>> levelImages;  // [pair][level]
    std::vector<double> wall, cpu;
};

double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// max_disk_radius of the dataset a material was trained on (its training.dataset), if readable.
std::optional<double> trainingDiskRadius(const Material& material) {
    const nlohmann::json& t = material.training;
    if (!t.is_object() || !t.contains("dataset") || !t["dataset"].is_string()) return std::nullopt;
    std::ifstream in(fs::path(t["dataset"].get<std::string>()) / "dataset.json");
    if (!in) return std::nullopt;
    const nlohmann::json d = nlohmann::json::parse(in, nullptr, false);
    if (!d.is_object() || !d.contains("max_disk_radius") || !d["max_disk_radius"].is_number()) return std::nullopt;
    return d["max_disk_radius"].get<double>();
}

// Draws one frame and records its wall-clock and process CPU milliseconds.
void timedDraw(Renderer& renderer, const Shot& shot, const ShaderOptions& options, std::vector<double>& wall, std::vector<double>& cpu) {
    const double cpu0 = processCpuMs();
    wall.push_back(renderer.draw(shot, options));
    cpu.push_back(processCpuMs() - cpu0);
}

double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

ErrorMeasures mean(const std::vector<ErrorMeasures>& v) {
    ErrorMeasures m;
    for (const ErrorMeasures& e : v) {
        m.psnrLinear += e.psnrLinear / v.size();
        m.psnrSrgb += e.psnrSrgb / v.size();
        m.ssim += e.ssim / v.size();
    }
    return m;
}

Image render(Renderer& renderer, const Shot& shot, const ShaderOptions& options) {
    renderer.draw(shot, options);
    return renderer.readback();
}

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// RFC 4180: a field with a comma or a quote is quoted, its quotes doubled.
std::string csvText(const std::string& t) {
    if (t.find_first_of(",\"") == std::string::npos) return t;
    std::string q = "\"";
    for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string csvField(double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v) : ""; }

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Error against run time of the NeuMIP renderer's variants (docs/report.md)."};
    std::vector<std::string> materialFolders;
    std::string viewsFile = "scenes/evaluation/plane_views.json", flatFile = "scenes/evaluation/flat_levels.json";
    std::string outFolder = "report", cacheFolder = "report/cache", backend = "osmesa", timingView = "tilt45_L45";
    ReferenceSettings ref;
    ref.binary = NEUMIP_REFERENCE;
    ref.rendererCode = fs::path(NEUMIP_SOURCE_DIR) / "reference";
    int frames = 11, warmup = 2, timingSize = 512;
    bool noiseFloor = true;
    int classicRays = 4;
    app.add_option("--materials", materialFolders, "trained material folders (default: materials/*.neumip, materials/variants/*.neumip)");
    app.add_option("--classic-rays", classicRays, "rays per texel and axis when baking the classic baseline's maps")->check(CLI::Range(1, 16));
    app.add_option("--views", viewsFile, "evaluation views (plane, orthographic)")->check(CLI::ExistingFile);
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

        auto context = gl::createContext(gl::parseBackend(backend));
        const std::string glName = fmt::format("{} ({}, {})", context->renderer(), context->backendName(), context->version());
        std::fprintf(stderr, "%s\n", glName.c_str());

        std::vector<std::unique_ptr<MaterialEntry>> materials;
        for (const std::string& folder : materialFolders) {
            auto m = std::make_unique<MaterialEntry>();
            m->folder = folder;
            m->material = loadMaterial(folder);
            m->name = m->material.name;
            const fs::path source = reference::resolveSourcePath(folder);
            m->panel = source.stem().string();
            m->sizeVariant = fs::path(folder).lexically_normal().parent_path().filename() == "variants";
            const bool firstOfPanel = std::none_of(materials.begin(), materials.end(), [&](auto& o) { return o->panel == m->panel; });
            if (firstOfPanel) {
                const auto bakeStart = std::chrono::steady_clock::now();
                m->classic = std::make_unique<ClassicMaterial>(
                    bakeClassic(reference::loadSource(source), m->material.pyramid.resolution, classicRays));
                m->classicRenderer = std::make_unique<Renderer>(*context);
                m->classicRenderer->setMaterial(*m->classic);
                std::fprintf(stderr, "classic maps of %s baked (%.1f s)\n", m->panel.c_str(), secondsSince(bakeStart));
            }
            m->half = std::make_unique<Renderer>(*context);
            m->half->setMaterial(m->material, LatentPrecision::Half);
            if (!m->sizeVariant) {  // size variants are drawn with half-float latents only
                m->full = std::make_unique<Renderer>(*context);
                m->full->setMaterial(m->material, LatentPrecision::Float);
            }
            materials.push_back(std::move(m));
        }

        // Variants. Error images use the specialised shader without folded scene constants, so one
        // program serves every view (folding changes only where constants are computed); the timed
        // frames fold them, as captures do.
        std::vector<Variant> variants;
        for (auto& m : materials) {
            variants.push_back({m.get(), "NeuMIP", m->half.get(), {}});
            if (m->sizeVariant) continue;  // a size variant answers one question: its error for its time
            variants.push_back({m.get(), "float latents", m->full.get(), {}});
            variants.push_back({m.get(), "general shader", m->half.get(), {.specialise = false}});
            if (m->material.offset) variants.push_back({m.get(), "offset off", m->half.get(), {}, false});
            if (m->classic) variants.push_back({m.get(), "classic POM", m->classicRenderer.get(), {}});
        }

        // References: per view (seed 1, and seed 2 for the noise floor) and per flat pair.
        std::map<std::string, std::vector<Image>> viewRef, viewRef2;  // by panel
        std::map<std::string, std::vector<std::vector<Image>>> levelRef;  // by panel: [pair][level]
        std::map<std::string, std::vector<ErrorMeasures>> noise;
        for (auto& m : materials) {
            if (viewRef.count(m->panel)) continue;
            for (const Shot& v : views) {
                Shot s = v;
                s.material = m->folder;
                viewRef[m->panel].push_back(cache.render(s, 1));
                if (noiseFloor) {
                    viewRef2[m->panel].push_back(cache.render(s, 2));
                    noise[m->panel].push_back(measureError(viewRef2[m->panel].back(), viewRef[m->panel].back(), s.exposure));
                }
            }
            for (const Shot& f : flats) {
                Shot s = f;
                s.material = m->folder;
                s.level = 0.0f;
                s.width = s.height = m->material.pyramid.resolution;  // flat: one pixel per level-0 texel
                // The reference at level l: the σ0 image blurred to σ_l = σ0 2^l (docs/conventions.md, "Dataset levels").
                const Image sigma0Image = cache.render(s, 1);
                const double sigma0 = m->material.baseRadius;
                levelRef[m->panel].emplace_back();
                for (int l = 0; l < m->material.pyramid.levelCount(); ++l)
                    levelRef[m->panel].back().push_back(periodicGaussianBlur(sigma0Image, extraBlurSigma(sigma0 * std::exp2(l), sigma0)));
            }
        }
        std::fprintf(stderr, "references ready (%.0f s)\n", secondsSince(runStart));

        // Errors.
        for (Variant& v : variants) {
            const MaterialEntry& m = *v.material;
            for (size_t k = 0; k < views.size(); ++k) {
                Shot s = views[k];
                s.material = m.folder;
                s.offset = v.offset;
                v.images.push_back(render(*v.renderer, s, v.options));
                v.views.push_back(measureError(v.images.back(), viewRef[m.panel][k], s.exposure));
            }
            const int levels = m.material.pyramid.levelCount();
            std::vector<std::vector<ErrorMeasures>> perLevel(levels);  // [level][pair]
            for (size_t p = 0; p < flats.size(); ++p) {
                v.levelImages.emplace_back();
                for (int l = 0; l < levels; ++l) {
                    Shot s = flats[p];
                    s.material = m.folder;
                    s.offset = v.offset;
                    s.level = float(l);
                    v.levelImages.back().push_back(render(*v.renderer, s, v.options));
                    perLevel[l].push_back(measureError(v.levelImages.back().back(), levelRef[m.panel][p][l], s.exposure));
                }
            }
            for (const auto& pairs : perLevel) v.levels.push_back(mean(pairs));
            std::fprintf(stderr, "error %s / %s: %.2f dB linear (%.0f s)\n", m.name.c_str(), v.name.c_str(), mean(v.views).psnrLinear,
                         secondsSince(runStart));
        }

        // Pictures: per source and chosen view, reference | NeuMIP | offset off | classic POM.
        const std::vector<std::string> pictureViews{"tilt45_L45", "top_l0_L12"};
        std::vector<std::string> pictures;
        fs::create_directories(fs::path(outFolder) / "images");
        for (auto& m : materials) {
            if (!m->classic) continue;  // the panel's first material, the one trained from its source
            for (const std::string& name : pictureViews) {
                const auto at = std::find_if(views.begin(), views.end(), [&](const Shot& s) { return s.name == name; });
                if (at == views.end()) continue;
                const size_t k = at - views.begin();
                std::vector<const Image*> row{&viewRef[m->panel][k]};
                for (const char* variantName : {"NeuMIP", "offset off", "classic POM"})
                    for (const Variant& v : variants)
                        if (v.material == m.get() && v.name == variantName) row.push_back(&v.images[k]);
                const int w = row.front()->width, h = row.front()->height;
                Image mosaic(w * int(row.size()), h, 3);
                for (size_t c = 0; c < row.size(); ++c) {
                    const Image shown = toneMap(*row[c], at->exposure);
                    for (int y = 0; y < h; ++y)
                        for (int x = 0; x < w; ++x)
                            for (int ch = 0; ch < 3; ++ch) mosaic.at(int(c) * w + x, y, ch) = shown.at(x, y, ch);
                }
                const std::string file = fmt::format("images/{}_{}.png", m->panel, name);
                writeImage(fs::path(outFolder) / file, mosaic);
                pictures.push_back(file);
            }
        }

        // Half against float latents: the worst pixel and the worst image over views and levels.
        double worstAbs = 0.0, worstPsnr = INFINITY;
        std::string worstAbsWhere = "every image identical", worstPsnrWhere = "every image identical";
        for (size_t a = 0; a + 1 < variants.size(); ++a) {
            if (variants[a].name != "NeuMIP" || variants[a + 1].name != "float latents") continue;
            const Variant& h = variants[a];
            const Variant& f = variants[a + 1];  // the same material's, pushed right after
            auto compare = [&](const Image& x, const Image& y, const std::string& where) {
                const double d = maxAbsDifference(x, y), p = psnr(x, y, 1.0);
                if (d > worstAbs) worstAbs = d, worstAbsWhere = where;
                if (p < worstPsnr) worstPsnr = p, worstPsnrWhere = where;
            };
            for (size_t k = 0; k < views.size(); ++k) compare(h.images[k], f.images[k], h.material->name + " " + views[k].name);
            for (size_t p = 0; p < flats.size(); ++p)
                for (size_t l = 0; l < h.levelImages[p].size(); ++l)
                    compare(h.levelImages[p][l], f.levelImages[p][l], fmt::format("{} {} level {}", h.material->name, flats[p].name, l));
        }

        // Timing: the chosen view at timingSize², every variant interleaved, plus the floor.
        const auto timed = std::find_if(views.begin(), views.end(), [&](const Shot& s) { return s.name == timingView; });
        if (timed == views.end()) throw std::runtime_error("--timing-view " + timingView + ": no such view");
        Variant floor{nullptr, "trivial shader", materials.front()->half.get(), {}};
        std::vector<Variant*> clocked;
        for (Variant& v : variants) clocked.push_back(&v);
        clocked.push_back(&floor);
        auto timingShot = [&](const Variant& v) {
            Shot s = *timed;
            s.material = v.material ? v.material->folder : materials.front()->folder;
            s.width = s.height = timingSize;
            s.offset = v.offset;
            if (!v.material) s.view = ShotView::Constant;
            return s;
        };
        auto timingOptions = [](const Variant& v) {
            ShaderOptions o = v.options;
            o.foldSceneConstants = o.specialise;
            return o;
        };
        for (Variant* v : clocked) {
            const Shot s = timingShot(*v);
            for (int k = 0; k <= warmup; ++k) v->renderer->draw(s, timingOptions(*v));  // the first compiles
        }
        for (int k = 0; k < frames; ++k)
            for (Variant* v : clocked) timedDraw(*v->renderer, timingShot(*v), timingOptions(*v), v->wall, v->cpu);
        const double floorMs = median(floor.wall), floorCpu = median(floor.cpu);

        // What specialisation saves, per scene: the general and the specialised shader of the first
        // material with an offset module, interleaved like the variants.
        struct SpecialisationScene {
            std::string name;
            Shot shot;
            std::vector<double> generalMs, specialisedMs, generalCpu, specialisedCpu;
        };
        std::vector<SpecialisationScene> specialisation;
        const auto withOffset = std::find_if(materials.begin(), materials.end(), [](auto& m) { return m->material.offset.has_value(); });
        if (withOffset != materials.end()) {
            const MaterialEntry& m = **withOffset;
            Shot base = *timed;
            base.material = m.folder;
            base.width = base.height = timingSize;
            auto add = [&](const std::string& name, const std::function<void(Shot&)>& change) {
                Shot s = base;
                change(s);
                specialisation.push_back({name, s, {}, {}, {}, {}});
            };
            add("plane, orthographic, directional light", [](Shot&) {});
            add("plane, orthographic, offset off", [](Shot& s) { s.offset = false; });
            add("plane, orthographic, shadow off", [](Shot& s) { s.shadow = false; });
            add("plane, perspective, point light", [](Shot& s) {
                s.camera = Camera{};
                s.light.type = Light::Type::Point;
                s.light.position = {1.0f, 2.0f, 1.0f};
            });
            add("sphere, perspective, point light", [](Shot& s) {
                s.mesh = "sphere";
                s.camera = Camera{};
                s.light.type = Light::Type::Point;
                s.light.position = {1.0f, 2.0f, 1.0f};
            });
            add("flat, level 2 (no level computation)", [](Shot& s) {
                s.mode = ShotMode::Flat;
                s.level = 2.0f;
                s.wi = {0.3f, 0.4f};
                s.wo = {-0.2f, 0.1f};
            });
            const ShaderOptions general{.specialise = false}, specialised{.specialise = true, .foldSceneConstants = true};
            for (SpecialisationScene& sc : specialisation)
                for (int k = 0; k <= warmup; ++k) m.half->draw(sc.shot, general), m.half->draw(sc.shot, specialised);
            for (int k = 0; k < frames; ++k)
                for (SpecialisationScene& sc : specialisation) {
                    timedDraw(*m.half, sc.shot, general, sc.generalMs, sc.generalCpu);
                    timedDraw(*m.half, sc.shot, specialised, sc.specialisedMs, sc.specialisedCpu);
                }
        }
        std::fprintf(stderr, "timing done (%.0f s)\n", secondsSince(runStart));

        // CSV: one row per (variant, view), per (variant, level) and the per-variant means.
        fs::create_directories(outFolder);
        std::ofstream csv(fs::path(outFolder) / "results.csv");
        csv << "panel,material,variant,row,view,tilt_deg,texels_per_pixel,level,psnr_linear_db,psnr_srgb_db,ssim,ms_per_frame,cpu_ms_per_frame\n";
        auto row = [&](const std::string& panel, const std::string& material, const std::string& variant, const std::string& kind,
                       const std::string& view, double tilt, double rho, double level, const ErrorMeasures& e, double ms, double cpu) {
            csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csvText(panel), csvText(material), csvText(variant), csvText(kind),
                               csvText(view), csvField(tilt), csvField(rho),
                               csvField(level), csvField(e.psnrLinear), csvField(e.psnrSrgb), csvField(e.ssim), csvField(ms), csvField(cpu));
        };
        const double nan = std::nan("");
        for (const Variant& v : variants) {
            const MaterialEntry& m = *v.material;
            const double ms = median(v.wall), cpu = median(v.cpu);
            row(m.panel, m.name, v.name, "mean", "all views", nan, nan, nan, mean(v.views), ms, cpu);
            for (size_t k = 0; k < views.size(); ++k) {
                Shot s = views[k];
                row(m.panel, m.name, v.name, "view", s.name, planeTiltDegrees(s), planeTexelsPerPixel(s, m.material.pyramid.resolution),
                    planeShotLevel(s, m.material), v.views[k], nan, nan);
            }
            for (size_t l = 0; l < v.levels.size(); ++l)
                row(m.panel, m.name, v.name, "level", "flat pairs", nan, std::exp2(double(l)), double(l), v.levels[l], nan, nan);
        }
        for (const auto& [panel, n] : noise) {
            row(panel, "reference", "reference, 2nd seed", "mean", "all views", nan, nan, nan, mean(n), nan, nan);
            for (size_t k = 0; k < views.size(); ++k) row(panel, "reference", "reference, 2nd seed", "view", views[k].name, planeTiltDegrees(views[k]), nan, nan, n[k], nan, nan);
        }
        row("", "", "trivial shader", "floor", "", nan, nan, nan, {nan, nan, nan}, floorMs, floorCpu);
        for (const SpecialisationScene& sc : specialisation) {
            const MaterialEntry& m = **withOffset;
            row(m.panel, m.name, "general shader", "specialisation", sc.name, nan, nan, nan, {nan, nan, nan}, median(sc.generalMs), median(sc.generalCpu));
            row(m.panel, m.name, "specialised shader", "specialisation", sc.name, nan, nan, nan, {nan, nan, nan}, median(sc.specialisedMs),
                median(sc.specialisedCpu));
        }
        csv.close();

        // Markdown.
        const double runSeconds = secondsSince(runStart);
        std::ofstream md(fs::path(outFolder) / "report.md");
        md << "# Error against run time\n\n"
           << "Generated by `scripts/make-report.sh` (`neumip-report`, docs/report.md); every number below is in `results.csv`.\n\n"
           << fmt::format("- GL: {}\n", glName)
           << fmt::format("- Reference: `neumip-reference render`, {} paths per pixel, {} indirect bounce(s); {} renders made, {} taken from the cache "
                          "({:.0f} s rendering)\n", ref.spp, ref.bounces, cache.rendered(), cache.reused(), cache.renderSeconds())
           << fmt::format("- Error: {} plane views at {}x{} (`{}`), per-level error on {} flat direction pairs (`{}`)\n", views.size(),
                          views.front().width, views.front().height, viewsFile, flats.size(), flatFile)
           << fmt::format("- Run time: median wall-clock ms/frame (glFinish included) over {} interleaved frames at {}², view `{}`, "
                          "scene constants folded; CPU: process CPU ms/frame (all llvmpipe threads)\n", frames, timingSize, timingView)
           << fmt::format("- `neumip-report` ran {:.0f} s\n\n", runSeconds)
           << "![error against run time](error_vs_time.png)\n\n"
           << "## Variants: mean over the views\n\n"
           << "PSNR in dB (linear radiance, peak 1; tone-mapped sRGB), SSIM on tone-mapped sRGB; means of the per-view values; "
              "`worst` is the lowest linear PSNR of any view.\n\n"
           << "| material | variant | ms/frame | CPU ms | PSNR linear | PSNR sRGB | SSIM | worst view (linear) |\n|---|---|---:|---:|---:|---:|---:|---|\n";
        for (const Variant& v : variants) {
            const ErrorMeasures e = mean(v.views);
            const auto w = std::min_element(v.views.begin(), v.views.end(), [](auto& a, auto& b) { return a.psnrLinear < b.psnrLinear; });
            md << fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | {:.4f} | {:.2f} ({}) |\n", v.material->name, v.name, median(v.wall),
                              median(v.cpu), e.psnrLinear, e.psnrSrgb, e.ssim, w->psnrLinear, views[w - v.views.begin()].name);
        }
        for (const auto& [panel, n] : noise) {
            const ErrorMeasures e = mean(n);
            md << fmt::format("| {} (source) | reference, 2nd seed | | | {:.2f} | {:.2f} | {:.4f} | |\n", panel, e.psnrLinear, e.psnrSrgb, e.ssim);
        }
        md << fmt::format("| | trivial shader (floor) | {:.1f} | {:.1f} | | | | |\n\n", floorMs, floorCpu);
        md << "`reference, 2nd seed` is a second reference render (other seed) measured against the first: the Monte Carlo noise of "
              "the references. A noise-free perfect method would score about 3 dB higher in linear PSNR than this row.\n\n";
        md << fmt::format("**Half-float against float latents** (every view and level of every material): largest difference of any pixel "
                          "{:.3g} (linear radiance, {}); lowest PSNR between the two images {:.1f} dB ({}).\n\n", worstAbs, worstAbsWhere,
                          worstPsnr, worstPsnrWhere)
           << "The trainer exports the latents as half floats (`pyramid.exr`, `offset.exr`), so RGBA16F textures hold them exactly and "
              "the two precisions differ only by what the GL pipeline does with them; 0 means bit-identical images.\n\n";

        if (!specialisation.empty()) {
            const std::string name = (*withOffset)->name;
            md << "## Leaving out what a scene does not need: general against specialised shader, per scene\n\n"
               << fmt::format("`{}` at {}² (flat: {}²), {} interleaved frames; the specialised shader leaves out the offset module when the "
                              "scene switches it off, the shadow factor when off, the level computation of a flat shot, and folds the plane's "
                              "frame and fixed light and view directions (docs/rendering.md, \"Specialisation\"). Same images "
                              "(tests/render/specialisation_test.cpp).\n\n",
                              name, timingSize, (*withOffset)->material.pyramid.resolution, frames)
               << "| scene | general ms | specialised ms | saved ms | saved CPU ms | saved % (CPU) |\n|---|---:|---:|---:|---:|---:|\n";
            for (const SpecialisationScene& sc : specialisation) {
                const double g = median(sc.generalMs), sp = median(sc.specialisedMs), gc = median(sc.generalCpu), sc2 = median(sc.specialisedCpu);
                md << fmt::format("| {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {:.0f} % |\n", sc.name, g, sp, g - sp, gc - sc2, 100.0 * (gc - sc2) / gc);
            }
            md << "\n";
        }

        // Inside and outside the directions the materials were trained on: the decoder extrapolates
        // outside, the classic baseline does not care.
        {
            // The first material's dataset stands for the shipped ones; 0.95 is neumip-reference's default.
            const std::optional<double> firstRadius = trainingDiskRadius(materials.front()->material);
            const double radius = firstRadius.value_or(0.95);
            const std::string radiusFrom = firstRadius ? materials.front()->material.training["dataset"].get<std::string>()
                                                       : "the default of `neumip-reference dataset`";
            std::string otherRanges;
            for (const auto& m : materials) {
                const std::optional<double> r = trainingDiskRadius(m->material);
                if (r && std::abs(*r - radius) > 1e-9) otherRanges += fmt::format(" `{}` was trained on |xy| ≤ {:g}.", m->name, *r);
            }
            auto diskRadius = [](glm::vec3 d) {  // |xy| in the plane's local frame (its normal is +y)
                d = glm::normalize(d);
                return std::sqrt(std::max(0.0f, 1.0f - d.y * d.y));
            };
            std::vector<bool> inside;
            std::string outsideNames;
            for (const Shot& v : views) {
                const bool in = diskRadius(v.light.direction) <= radius + 1e-6 && diskRadius(v.camera.position - v.camera.target) <= radius + 1e-6;
                inside.push_back(in);
                if (!in) outsideNames += (outsideNames.empty() ? "" : ", ") + v.name;
            }
            md << "## Inside and outside the training directions\n\n"
               << fmt::format("Mean linear PSNR (dB) over the views whose ωi and ωo both lie inside the shipped datasets' direction disk "
                              "(|xy| ≤ {:g}, i.e. at least {:.0f}° above the horizon; from {}) and over the others ({}), where a decoder "
                              "trained on that disk extrapolates.{}\n\n",
                              radius, std::asin(std::sqrt(1.0 - radius * radius)) * 180.0 / M_PI, radiusFrom, outsideNames, otherRanges)
               << "| material | variant | inside: linear | inside: sRGB | outside: linear | outside: sRGB |\n|---|---|---:|---:|---:|---:|\n";
            for (const Variant& v : variants) {
                if (v.name == "float latents" || v.name == "general shader") continue;  // same images as NeuMIP
                std::vector<ErrorMeasures> in, out;
                for (size_t k = 0; k < views.size(); ++k) (inside[k] ? in : out).push_back(v.views[k]);
                const ErrorMeasures a = mean(in), b = mean(out);
                md << fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", v.material->name, v.name, a.psnrLinear, a.psnrSrgb,
                                  b.psnrLinear, b.psnrSrgb);
            }
            md << "\n";
        }

        // Sizes: each size variant beside the shipped material of its source.
        if (std::any_of(materials.begin(), materials.end(), [](auto& m) { return m->sizeVariant; })) {
            md << "## Model sizes (same data, seed and 10-minute budget; one size changed)\n\n"
               << "| material | latent channels | RGBA fetches per lookup | network width | decoder multiply-adds | offset multiply-adds "
                  "| ms/frame | CPU ms | PSNR linear | PSNR sRGB | SSIM | level 0 / 3 / 7 (flat, linear) |\n"
               << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
            for (const Variant& v : variants) {
                if (v.name != "NeuMIP") continue;
                const Material& mat = v.material->material;
                const bool panelHasSizes = std::any_of(materials.begin(), materials.end(),
                                                       [&](auto& o) { return o->sizeVariant && o->panel == v.material->panel; });
                if (!panelHasSizes || (!v.material->sizeVariant && v.material->name != v.material->panel)) continue;
                const ErrorMeasures e = mean(v.views);
                auto level = [&](size_t l) { return l < v.levels.size() ? fmt::format("{:.2f}", v.levels[l].psnrLinear) : std::string("–"); };
                md << fmt::format("| {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | {:.4f} | {} / {} / {} |\n", mat.name,
                                  mat.pyramid.channels, (mat.pyramid.channels + 3) / 4,
                                  mat.decoder.layers.size() > 1 ? mat.decoder.layers.front().outputs : 0, mat.decoder.multiplyAdds(),
                                  mat.offset ? mat.offset->network.multiplyAdds() : 0, median(v.wall), median(v.cpu), e.psnrLinear,
                                  e.psnrSrgb, e.ssim, level(0), level(3), level(7));
            }
            md << "\n";
        }

        md << "## Pictures\n\nEach: reference | NeuMIP | offset off | classic POM (tone-mapped at the view's exposure). `tilt45_L45` lies "
              "inside the training directions, `top_l0_L12` (light 12° above the horizon) outside.\n\n";
        for (const std::string& file : pictures) md << fmt::format("`{}`\n\n![{}]({})\n\n", file, file, file);

        // The per-view and per-level tables: the shipped materials' full model, offset off and the
        // classic baseline (the size variants are in the variant table and the plot).
        auto detailed = [](const Variant& v) {
            return !v.material->sizeVariant && (v.name == "NeuMIP" || v.name == "offset off" || v.name == "classic POM");
        };
        auto columnName = [](const Variant& v) { return v.material->name + (v.name == "NeuMIP" ? "" : " (" + v.name + ")"); };
        md << "## Per view: linear PSNR (dB) of the full model, the model without offset, the classic baseline and the reference noise\n\n";
        md << "| view | tilt ° | texels/pixel | GL level |";
        for (const Variant& v : variants)
            if (detailed(v)) md << " " << columnName(v) << " |";
        for (const auto& [panel, n] : noise) md << " " << panel << " 2nd seed |";
        md << "\n|---|---:|---:|---:|";
        for (const Variant& v : variants)
            if (detailed(v)) md << "---:|";
        for (size_t k = 0; k < noise.size(); ++k) md << "---:|";
        md << "\n";
        const Material& first = materials.front()->material;
        for (size_t k = 0; k < views.size(); ++k) {
            md << fmt::format("| {} | {:.0f} | {:.3g} | {:.2f} |", views[k].name, planeTiltDegrees(views[k]),
                              planeTexelsPerPixel(views[k], first.pyramid.resolution), planeShotLevel(views[k], first));
            for (const Variant& v : variants)
                if (detailed(v)) md << fmt::format(" {:.2f} |", v.views[k].psnrLinear);
            for (const auto& [panel, n] : noise) md << fmt::format(" {:.2f} |", n[k].psnrLinear);
            md << "\n";
        }
        md << fmt::format("\n(texels/pixel and level for a {}-texel pyramid of {} levels; every shipped material has that size.)\n\n",
                          first.pyramid.resolution, first.pyramid.levelCount());

        md << "## Per pyramid level: flat renders against the blurred σ0 reference, linear PSNR (dB), mean over the pairs\n\n";
        md << "| level | σ (texels) |";
        size_t maxLevels = 0;
        for (const Variant& v : variants)
            if (detailed(v)) {
                md << " " << columnName(v) << " |";
                maxLevels = std::max(maxLevels, v.levels.size());
            }
        md << "\n|---:|---:|";
        for (const Variant& v : variants)
            if (detailed(v)) md << "---:|";
        md << "\n";
        for (size_t l = 0; l < maxLevels; ++l) {
            md << fmt::format("| {} | {:g} |", l, first.baseRadius * std::exp2(double(l)));
            for (const Variant& v : variants)
                if (detailed(v)) md << (l < v.levels.size() ? fmt::format(" {:.2f} |", v.levels[l].psnrLinear) : " |");
            md << "\n";
        }
        md << "\n";
        std::fprintf(stderr, "wrote %s/report.md and results.csv (%.0f s; %d references rendered, %d cached)\n", outFolder.c_str(), runSeconds,
                     cache.rendered(), cache.reused());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neumip-report: %s\n", e.what());
        return 1;
    }
    return 0;
}
