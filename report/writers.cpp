#include "report/writers.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>

#include <fmt/format.h>

#include "imaging/tonemap.h"
#include "report/shot_level.h"

namespace neumip {

namespace fs = std::filesystem;

std::string csvText(const std::string& t) {
    if (t.find_first_of(",\"") == std::string::npos) return t;
    std::string q = "\"";
    for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string csvField(double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v) : ""; }

std::vector<std::string> writePictures(const fs::path& folder, const std::vector<std::unique_ptr<MaterialEntry>>& materials,
                                       const std::vector<Variant>& variants, const std::vector<Shot>& views,
                                       const References& references, const std::vector<std::string>& pictureViews) {
    std::vector<std::string> pictures;
    fs::create_directories(folder / "images");
    for (const auto& m : materials) {
        if (!m->classic) continue;  // the panel's first material, the one trained from its source
        for (const std::string& name : pictureViews) {
            const auto at = std::find_if(views.begin(), views.end(), [&](const Shot& s) { return s.name == name; });
            if (at == views.end()) continue;
            const size_t k = at - views.begin();
            std::vector<const Image*> row{&references.views.at(m->panel)[k]};
            for (const VariantInfo& info : kVariants)
                if (info.detailed)
                    if (const Variant* v = findVariant(variants, m.get(), info.kind)) row.push_back(&v->images[k]);
            const int w = row.front()->width, h = row.front()->height;
            Image mosaic(w * int(row.size()), h, 3);
            for (size_t c = 0; c < row.size(); ++c) {
                const Image shown = toneMap(*row[c], at->exposure);
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x)
                        for (int ch = 0; ch < 3; ++ch) mosaic.at(int(c) * w + x, y, ch) = shown.at(x, y, ch);
            }
            const std::string file = fmt::format("images/{}_{}.png", m->panel, name);
            writeImage(folder / file, mosaic);
            pictures.push_back(file);
        }
    }
    return pictures;
}

void writeCsv(const fs::path& file, const ReportResults& results) {
    const std::vector<Variant>& variants = *results.variants;
    const std::vector<Shot>& views = *results.views;
    const auto& noise = results.references->noise;
    const auto& specialisation = results.specialisation;
    std::ofstream csv(file);
    csv << "panel,material,variant,row,view,tilt_deg,texels_per_pixel,level,psnr_linear_db,psnr_srgb_db,ssim,ms_per_frame,cpu_ms_per_frame\n";
    auto row = [&](const std::string& panel, const std::string& material, const std::string& variant, const std::string& kind,
                   const std::string& view, double tilt, double rho, double level, const ErrorMeasures& e, double ms, double cpu) {
        csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csvText(panel), csvText(material), csvText(variant), csvText(kind),
                           csvText(view), csvField(tilt), csvField(rho),
                           csvField(level), csvField(e.psnrLinear), csvField(e.psnrSrgb), csvField(e.ssim), csvField(ms), csvField(cpu));
    };
    const double nan = std::nan("");
    if (!results.spheresOnly) {
        for (const Variant& v : variants) {
            const MaterialEntry& m = *v.material;
            const double ms = median(v.timing.wall), cpu = median(v.timing.cpu);
            row(m.panel, m.name, v.name(), "mean", "all views", nan, nan, nan, mean(v.views), ms, cpu);
            for (size_t k = 0; k < views.size(); ++k) {
                Shot s = views[k];
                row(m.panel, m.name, v.name(), "view", s.name, planeTiltDegrees(s), planeTexelsPerPixel(s, m.material.pyramid.resolution),
                    planeShotLevel(s, m.material), v.views[k], nan, nan);
            }
            for (size_t l = 0; l < v.levels.size(); ++l)
                row(m.panel, m.name, v.name(), "level", "flat pairs", nan, std::exp2(double(l)), double(l), v.levels[l], nan, nan);
        }
        for (const auto& [panel, n] : noise) {
            row(panel, "reference", "reference, 2nd seed", "mean", "all views", nan, nan, nan, mean(n), nan, nan);
            for (size_t k = 0; k < views.size(); ++k) row(panel, "reference", "reference, 2nd seed", "view", views[k].name, planeTiltDegrees(views[k]), nan, nan, n[k], nan, nan);
        }
        row("", "", "trivial shader", "floor", "", nan, nan, nan, {nan, nan, nan}, median(results.floor.wall), median(results.floor.cpu));
        for (const SpecialisationScene& sc : specialisation) {
            const MaterialEntry& m = *results.specialisationMaterial;
            row(m.panel, m.name, "general shader", "specialisation", sc.name, nan, nan, nan, {nan, nan, nan}, median(sc.general.wall), median(sc.general.cpu));
            row(m.panel, m.name, "specialised shader", "specialisation", sc.name, nan, nan, nan, {nan, nan, nan}, median(sc.specialised.wall),
                median(sc.specialised.cpu));
        }
    }
    if (!results.sphereViews || results.sphereViews->empty()) return;
    // The sphere views, after every plane row: `sphere mean` and `sphere` rows, views named sphere_*.
    const std::vector<Shot>& spheres = *results.sphereViews;
    for (const Variant& v : variants) {
        const MaterialEntry& m = *v.material;
        row(m.panel, m.name, v.name(), "sphere mean", "all sphere views", nan, nan, nan, mean(v.spheres).error, nan, nan);
        for (size_t k = 0; k < spheres.size(); ++k)
            row(m.panel, m.name, v.name(), "sphere", spheres[k].name, nan, nan, nan, v.spheres[k].error, nan, nan);
    }
    for (const auto& [panel, n] : results.sphereReferences->noise) {
        row(panel, "reference", "reference, 2nd seed", "sphere mean", "all sphere views", nan, nan, nan, mean(n).error, nan, nan);
        for (size_t k = 0; k < spheres.size(); ++k)
            row(panel, "reference", "reference, 2nd seed", "sphere", spheres[k].name, nan, nan, nan, n[k].error, nan, nan);
    }
}

namespace {

// report.md, section by section; each section reads the results through these names.
class Markdown {
public:
    Markdown(std::ostream& out, const ReportResults& r)
        : md(out), results(r), materials(*r.materials), variants(*r.variants), views(*r.views), flats(*r.flats),
          noise(r.references->noise), specialisation(r.specialisation), pictures(r.pictures), glName(r.glName),
          viewsFile(r.viewsFile), flatFile(r.flatFile), timingView(r.timingView), ref(r.reference), frames(r.timing.frames),
          timingSize(r.timing.size), runSeconds(r.runSeconds), floorMs(median(r.floor.wall)), floorCpu(median(r.floor.cpu)),
          worstAbs(r.precision.worstAbs), worstPsnr(r.precision.worstPsnr), worstAbsWhere(r.precision.worstAbsWhere),
          worstPsnrWhere(r.precision.worstPsnrWhere), precisionMeasured(r.precision.measured) {}

    // The settings, the variants' means, the reference noise, the floor and half against float.
    void summary() {
        md << "# Error against run time\n\n"
           << "Generated by `scripts/make-report.sh` (`neumip-report`, docs/report.md); every number below is in `results.csv`.\n\n"
           << fmt::format("- GL: {}\n", glName)
           << fmt::format("- Reference: `neumip-reference render`, {} paths per pixel, {} indirect bounce(s); {} renders made, {} taken from the cache "
                          "({:.0f} s rendering)\n", ref.spp, ref.bounces, results.referencesRendered, results.referencesReused, results.referenceSeconds)
           << fmt::format("- Error: {} plane views at {}x{} (`{}`), per-level error on {} flat direction pairs (`{}`)\n", views.size(),
                          views.front().width, views.front().height, viewsFile, flats.size(), flatFile)
           << sphereLine()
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
            md << fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | {:.4f} | {:.2f} ({}) |\n", v.material->name, v.name(), median(v.timing.wall),
                              median(v.timing.cpu), e.psnrLinear, e.psnrSrgb, e.ssim, w->psnrLinear, views[w - v.views.begin()].name);
        }
        for (const auto& [panel, n] : noise) {
            const ErrorMeasures e = mean(n);
            md << fmt::format("| {} (source) | reference, 2nd seed | | | {:.2f} | {:.2f} | {:.4f} | |\n", panel, e.psnrLinear, e.psnrSrgb, e.ssim);
        }
        md << fmt::format("| | trivial shader (floor) | {:.1f} | {:.1f} | | | | |\n\n", floorMs, floorCpu);
        md << "`reference, 2nd seed` is a second reference render (other seed) measured against the first: the Monte Carlo noise of "
              "the references. A noise-free perfect method would score about 3 dB higher in linear PSNR than this row.\n\n";
        if (!precisionMeasured) return;  // --variants left out one of the two precisions
        md << fmt::format("**Half-float against float latents** (every view and level of every material): largest difference of any pixel "
                          "{:.3g} (linear radiance, {}); lowest PSNR between the two images {:.1f} dB ({}).\n\n", worstAbs, worstAbsWhere,
                          worstPsnr, worstPsnrWhere)
           << "The trainer exports the latents as half floats (`pyramid.exr`, `offset.exr`), so RGBA16F textures hold them exactly and "
              "the two precisions differ only by what the GL pipeline does with them; 0 means bit-identical images.\n\n";

    }
    // General against specialised shader, per scene.
    void specialisationTable() {
        if (!specialisation.empty()) {
            const std::string name = results.specialisationMaterial->name;
            md << "## Leaving out what a scene does not need: general against specialised shader, per scene\n\n"
               << fmt::format("`{}` at {}² (flat: {}²), {} interleaved frames; the specialised shader leaves out the offset module when the "
                              "scene switches it off, the shadow factor when off, the level computation of a flat shot, and folds the plane's "
                              "frame and fixed light and view directions (docs/rendering.md, \"Specialisation\"). Same images "
                              "(tests/render/specialisation_test.cpp).\n\n",
                              name, timingSize, results.specialisationMaterial->material.pyramid.resolution, frames)
               << "| scene | general ms | specialised ms | saved ms | saved CPU ms | saved % (CPU) |\n|---|---:|---:|---:|---:|---:|\n";
            for (const SpecialisationScene& sc : specialisation) {
                const double g = median(sc.general.wall), sp = median(sc.specialised.wall), gc = median(sc.general.cpu), sc2 = median(sc.specialised.cpu);
                md << fmt::format("| {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {:.0f} % |\n", sc.name, g, sp, g - sp, gc - sc2, 100.0 * (gc - sc2) / gc);
            }
            md << "\n";
        }

    }
    // The direction disk of the datasets shipped before the authors' disk was adopted.
    static constexpr double kPreviousDiskRadius = 0.95;
    void trainingDirections() {
        // Inside and outside the directions the materials were trained on: the decoder extrapolates
        // outside, the classic baseline does not care.
        {
            // The first material's dataset stands for the shipped ones; 0.995 is neumip-reference's default.
            const std::optional<double> firstRadius = trainingDiskRadius(materials.front()->material);
            const double radius = firstRadius.value_or(0.995);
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
            // The trained disk, and the previous shipped datasets' (|xy| <= 0.95) when it differs: the
            // views between the two are the grazing lights and views the wider disk brought in.
            std::vector<double> radii{radius};
            if (std::abs(radius - kPreviousDiskRadius) > 1e-9) radii.push_back(kPreviousDiskRadius);
            for (const double r : radii) {
                std::vector<bool> inside;
                std::string outsideNames;
                for (const Shot& v : views) {
                    const bool in = diskRadius(v.light.direction) <= r + 1e-6 && diskRadius(v.camera.position - v.camera.target) <= r + 1e-6;
                    inside.push_back(in);
                    if (!in) outsideNames += (outsideNames.empty() ? "" : ", ") + v.name;
                }
                const double elevationDeg = std::asin(std::sqrt(1.0 - r * r)) * 180.0 / M_PI;
                if (r == radius) {
                    md << "## Inside and outside the training directions\n\n";
                    if (outsideNames.empty()) {
                        // A table whose outside half is all "–" says nothing: one sentence instead.
                        md << fmt::format("Every view's ωi and ωo lie inside the shipped datasets' direction disk (|xy| ≤ {:g}, i.e. at "
                                          "least {:.0f}° above the horizon; from {}).{}\n\n",
                                          r, elevationDeg, radiusFrom, otherRanges);
                        continue;
                    }
                    md << fmt::format("Mean linear PSNR (dB) over the views whose ωi and ωo both lie inside the shipped datasets' direction "
                                      "disk (|xy| ≤ {:g}, i.e. at least {:.0f}° above the horizon; from {}) and over the others ({}), where a "
                                      "decoder trained on that disk extrapolates.{}\n\n",
                                      r, elevationDeg, radiusFrom, outsideNames, otherRanges);
                } else {
                    md << fmt::format("The same split at the previous shipped datasets' disk (|xy| ≤ {:g}, {:.0f}° above the horizon): "
                                      "the views outside it ({}) are the grazing lights and views that the wider disk now covers.\n\n",
                                      r, elevationDeg, outsideNames);
                }
                md << "| material | variant | inside: linear | inside: sRGB | outside: linear | outside: sRGB |\n|---|---|---:|---:|---:|---:|\n";
                for (const Variant& v : variants) {
                    if (variantInfo(v.kind).sameImagesAsNeuMip) continue;
                    std::vector<ErrorMeasures> in, out;
                    for (size_t k = 0; k < views.size(); ++k) (inside[k] ? in : out).push_back(v.views[k]);
                    // "–" where no view falls on that side (the mean of nothing is not 0 dB).
                    auto cells = [](const std::vector<ErrorMeasures>& e) {
                        if (e.empty()) return std::string("– | –");
                        const ErrorMeasures m = mean(e);
                        return fmt::format("{:.2f} | {:.2f}", m.psnrLinear, m.psnrSrgb);
                    };
                    md << fmt::format("| {} | {} | {} | {} |\n", v.material->name, v.name(), cells(in), cells(out));
                }
                md << "\n";
            }
            md << "\n";
        }

    }
    void sizes() {
        // Sizes: each size variant beside the shipped material of its source.
        if (std::any_of(materials.begin(), materials.end(), [](auto& m) { return m->sizeVariant; })) {
            md << "## Model sizes (same data, seed and 10-minute budget; one size changed)\n\n"
               << "| material | latent channels | RGBA fetches per lookup | network width | decoder multiply-adds | offset multiply-adds "
                  "| ms/frame | CPU ms | PSNR linear | PSNR sRGB | SSIM | level 0 / 3 / 7 (flat, linear) |\n"
               << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
            for (const Variant& v : variants) {
                if (v.kind != VariantKind::NeuMip) continue;
                const Material& mat = v.material->material;
                const bool panelHasSizes = std::any_of(materials.begin(), materials.end(),
                                                       [&](auto& o) { return o->sizeVariant && o->panel == v.material->panel; });
                if (!panelHasSizes || (!v.material->sizeVariant && v.material->name != v.material->panel)) continue;
                const ErrorMeasures e = mean(v.views);
                auto level = [&](size_t l) { return l < v.levels.size() ? fmt::format("{:.2f}", v.levels[l].psnrLinear) : std::string("–"); };
                md << fmt::format("| {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | {:.4f} | {} / {} / {} |\n", mat.name,
                                  mat.pyramid.channels, layout::rgbaTextures(mat.pyramid.channels),
                                  mat.decoder.layers.size() > 1 ? mat.decoder.layers.front().outputs : 0, mat.decoder.multiplyAdds(),
                                  mat.offset ? mat.offset->network.multiplyAdds() : 0, median(v.timing.wall), median(v.timing.cpu), e.psnrLinear,
                                  e.psnrSrgb, e.ssim, level(0), level(3), level(7));
            }
            md << "\n";
        }

    }
    void pictureList() {
        md << "## Pictures\n\nEach: reference | NeuMIP | offset off | classic POM (tone-mapped at the view's exposure). `tilt45_L45` lies "
              "inside the training directions, `top_l0_L12` (light 12° above the horizon) outside.\n\n";
        for (const std::string& file : pictures) md << fmt::format("`{}`\n\n![{}]({})\n\n", file, file, file);
    }
    void perViewAndLevel() {
        // The per-view and per-level tables: the shipped materials' full model, offset off and the
        // classic baseline (the size variants are in the variant table and the plot).
        auto detailed = [](const Variant& v) {
            return !v.material->sizeVariant && variantInfo(v.kind).detailed;
        };
        auto columnName = [](const Variant& v) { return v.material->name + (v.kind == VariantKind::NeuMip ? "" : " (" + v.name() + ")"); };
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
    }

    std::string sphereLine() const {
        if (!results.sphereViews || results.sphereViews->empty()) return "";
        const Shot& s = results.sphereViews->front();
        return fmt::format("- Sphere views: {} shots of the unit sphere at {}x{} (`{}`), measured where both alphas are 1 (section \"Sphere views\")\n",
                           results.sphereViews->size(), s.width, s.height, results.sphereViewsFile);
    }
    // Sphere-only runs (--only-sphere): the settings, then the sphere section.
    void sphereSummary() {
        md << "# Sphere views\n\n"
           << "Generated by `neumip-report --only-sphere` (docs/report.md): the sphere views alone, no plane views, levels or timing; "
              "every number below is in `results.csv`.\n\n"
           << fmt::format("- GL: {}\n", glName)
           << fmt::format("- Reference: `neumip-reference render`, {} paths per pixel, {} indirect bounce(s); {} renders made, {} taken from the cache "
                          "({:.0f} s rendering)\n", ref.spp, ref.bounces, results.referencesRendered, results.referencesReused, results.referenceSeconds)
           << fmt::format("- `neumip-report` ran {:.0f} s\n\n", runSeconds);
    }
    // NeuMIP on the unit sphere against the reference, over the pixels both cover fully.
    void sphereViews() {
        if (!results.sphereViews || results.sphereViews->empty()) return;
        const std::vector<Shot>& spheres = *results.sphereViews;
        const auto& sphereNoise = results.sphereReferences->noise;
        auto vec = [](glm::vec3 v) { return fmt::format("({:.3g}, {:.3g}, {:.3g})", v.x, v.y, v.z); };
        md << "## Sphere views\n\n"
           << fmt::format("The unit sphere (`mesh: sphere`, uv_scale ({:g}, {:g})) at {}x{} (`{}`), rendered by the GL renderer "
                          "as the plane views are and by `neumip-reference render` (same spp, cache and seeds). Measured only over the pixels "
                          "that both alphas put wholly on the sphere: alpha 1 in the GL render (1 on the tessellated mesh, 0 elsewhere) and "
                          "alpha 1 in the reference (its alpha is the fraction of the pixel filter's samples that meet the analytic sphere). "
                          "PSNR over those pixels, SSIM over the 11 x 11 windows that lie wholly inside them. Both renderers treat each "
                          "shading point as a flat patch (the locally flat base assumption), so this measures NeuMIP's fit on a curved "
                          "surface, not the error of that assumption; near the silhouette and the poles the assumption itself fails "
                          "(docs/report.md, \"Sphere views\").\n\n",
                          spheres.front().uvScale.x, spheres.front().uvScale.y, spheres.front().width, spheres.front().height,
                          results.sphereViewsFile)
           << "| view | camera (position → target, fov) | light | pixels compared | SSIM windows |\n|---|---|---|---:|---:|\n";
        const Variant* first = nullptr;
        for (const Variant& v : variants)
            if (v.kind == VariantKind::NeuMip) {
                first = &v;
                break;
            }
        for (size_t k = 0; k < spheres.size(); ++k) {
            const Shot& s = spheres[k];
            const std::string light = s.light.type == Light::Type::Point
                                          ? fmt::format("point at {}, I = {:g}", vec(s.light.position), s.light.intensity)
                                          : fmt::format("directional toward {}, E = {:g}", vec(s.light.direction), s.light.intensity);
            md << fmt::format("| {} | {} → {}, {:g}° | {} | {} | {} |\n", s.name, vec(s.camera.position), vec(s.camera.target), s.camera.fovDeg,
                              light, first ? fmt::format("{} of {}", first->spheres[k].pixels, s.width * s.height) : std::string(),
                              first ? fmt::format("{}", first->spheres[k].ssimWindows) : std::string());
        }
        md << fmt::format("\n(pixels and windows of `{}`'s NeuMIP render against its reference; the mask follows the geometry and where the "
                          "reference's pixel-filter samples fell.)\n\n", first ? first->material->name : std::string("–"));
        md << "Per variant: the mean over the sphere views (linear PSNR, sRGB PSNR, SSIM), then linear PSNR (dB) per view.\n\n"
           << "| material | variant | PSNR linear | PSNR sRGB | SSIM |";
        for (const Shot& s : spheres) md << " " << s.name << " |";
        md << "\n|---|---|---:|---:|---:|";
        for (size_t k = 0; k < spheres.size(); ++k) md << "---:|";
        md << "\n";
        auto line = [&](const std::string& material, const std::string& variant, const std::vector<MaskedErrorMeasures>& e) {
            const ErrorMeasures m = mean(e).error;
            md << fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.4f} |", material, variant, m.psnrLinear, m.psnrSrgb, m.ssim);
            for (const MaskedErrorMeasures& x : e) md << fmt::format(" {:.2f} |", x.error.psnrLinear);
            md << "\n";
        };
        for (const Variant& v : variants)
            if (!variantInfo(v.kind).sameImagesAsNeuMip) line(v.material->name, v.name(), v.spheres);
        for (const auto& [panel, n] : sphereNoise) line(panel + " (source)", "reference, 2nd seed", n);
        md << "\n";
        if (!results.spherePictures.empty()) {
            md << "Each picture: reference | NeuMIP | offset off | classic POM (those the material has; tone-mapped) | the compared pixels "
                  "(white; grey: alpha 1 in one image only).\n\n";
            for (const std::string& file : results.spherePictures) md << fmt::format("`{}`\n\n![{}]({})\n\n", file, file, file);
        }
    }

private:
    std::ostream& md;
    const ReportResults& results;
    const std::vector<std::unique_ptr<MaterialEntry>>& materials;
    const std::vector<Variant>& variants;
    const std::vector<Shot>&views, &flats;
    const std::map<std::string, std::vector<ErrorMeasures>>& noise;
    const std::vector<SpecialisationScene>& specialisation;
    const std::vector<std::string>& pictures;
    const std::string &glName, &viewsFile, &flatFile, &timingView;
    const ReferenceSettings& ref;
    const int frames, timingSize;
    const double runSeconds, floorMs, floorCpu, worstAbs, worstPsnr;
    const std::string &worstAbsWhere, &worstPsnrWhere;
    const bool precisionMeasured;
};

}  // namespace

void writeMarkdown(const fs::path& file, const ReportResults& results) {
    std::ofstream out(file);
    Markdown md(out, results);
    if (results.spheresOnly) {
        md.sphereSummary();
        md.sphereViews();
        return;
    }
    md.summary();
    md.specialisationTable();
    md.trainingDirections();
    md.sizes();
    md.pictureList();
    md.perViewAndLevel();
    md.sphereViews();
}

}  // namespace neumip
