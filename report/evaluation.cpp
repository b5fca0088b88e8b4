#include "report/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "classic/classic_bake.h"
#include "imaging/metrics.h"
#include "imaging/periodic_blur.h"
#include "json/field_reader.h"
#include "reference/scene_render.h"

namespace neumip {

namespace fs = std::filesystem;

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::vector<std::unique_ptr<MaterialEntry>> loadMaterials(const std::vector<std::string>& folders, gl::Context& context,
                                                          int classicRays) {
    std::vector<std::unique_ptr<MaterialEntry>> materials;
    for (const std::string& folder : folders) {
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
            m->classicRenderer = std::make_unique<Renderer>(context);
            m->classicRenderer->setMaterial(*m->classic);
            std::fprintf(stderr, "classic maps of %s baked (%.1f s)\n", m->panel.c_str(), secondsSince(bakeStart));
        }
        m->half = std::make_unique<Renderer>(context);
        m->half->setMaterial(m->material, LatentPrecision::Half);
        if (!m->sizeVariant) {  // size variants are drawn with half-float latents only
            m->full = std::make_unique<Renderer>(context);
            m->full->setMaterial(m->material, LatentPrecision::Float);
        }
        materials.push_back(std::move(m));
    }
    return materials;
}

std::vector<Variant> makeVariants(const std::vector<std::unique_ptr<MaterialEntry>>& materials, const std::vector<VariantKind>& kinds) {
    std::vector<Variant> variants;
    for (const auto& m : materials)
        for (const VariantInfo& info : kVariants) {
            if (std::find(kinds.begin(), kinds.end(), info.kind) == kinds.end()) continue;
            // A size variant answers one question: its error for its time.
            if (m->sizeVariant && !info.forSizeVariants) continue;
            Variant v{m.get(), info.kind, m->half.get(), {}};
            switch (info.kind) {
                case VariantKind::NeuMip: break;
                case VariantKind::FloatLatents: v.renderer = m->full.get(); break;
                case VariantKind::GeneralShader: v.options.specialise = false; break;
                case VariantKind::OffsetOff:
                    if (!m->material.offset) continue;
                    v.offset = false;
                    break;
                case VariantKind::ClassicPom:
                    if (!m->classic) continue;
                    v.renderer = m->classicRenderer.get();
                    break;
            }
            variants.push_back(std::move(v));
        }
    return variants;
}

References renderReferences(const std::vector<std::unique_ptr<MaterialEntry>>& materials, const std::vector<Shot>& views,
                            const std::vector<Shot>& flats, ReferenceCache& cache, bool noiseFloor) {
    References r;
    for (const auto& m : materials) {
        if (r.views.count(m->panel)) continue;
        for (const Shot& v : views) {
            Shot s = v;
            s.material = m->folder;
            r.views[m->panel].push_back(cache.render(s, 1));
            if (noiseFloor) {
                r.views2[m->panel].push_back(cache.render(s, 2));
                r.noise[m->panel].push_back(measureError(r.views2[m->panel].back(), r.views[m->panel].back(), s.exposure));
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
            r.levels[m->panel].emplace_back();
            for (int l = 0; l < m->material.pyramid.levelCount(); ++l)
                r.levels[m->panel].back().push_back(periodicGaussianBlur(sigma0Image, extraBlurSigma(sigma0 * std::exp2(l), sigma0)));
        }
    }
    return r;
}

namespace {

Image render(Renderer& renderer, const Shot& shot, const ShaderOptions& options) {
    renderer.draw(shot, options);
    return renderer.readback();
}

}  // namespace

void evaluateErrors(Variant& v, const std::vector<Shot>& views, const std::vector<Shot>& flats, const References& references) {
    const MaterialEntry& m = *v.material;
    for (size_t k = 0; k < views.size(); ++k) {
        Shot s = views[k];
        s.material = m.folder;
        s.offset = v.offset;
        v.images.push_back(render(*v.renderer, s, v.options));
        v.views.push_back(measureError(v.images.back(), references.views.at(m.panel)[k], s.exposure));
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
            perLevel[l].push_back(measureError(v.levelImages.back().back(), references.levels.at(m.panel)[p][l], s.exposure));
        }
    }
    for (const auto& pairs : perLevel) v.levels.push_back(mean(pairs));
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

const Variant* findVariant(const std::vector<Variant>& variants, const MaterialEntry* material, VariantKind kind) {
    for (const Variant& v : variants)
        if (v.material == material && v.kind == kind) return &v;
    return nullptr;
}

PrecisionGap comparePrecisions(const std::vector<Variant>& variants, const std::vector<Shot>& views, const std::vector<Shot>& flats) {
    PrecisionGap g;
    for (const Variant& f : variants) {
        if (f.kind != VariantKind::FloatLatents) continue;
        const Variant* h = findVariant(variants, f.material, VariantKind::NeuMip);
        if (!h) continue;
        g.measured = true;
        auto compare = [&](const Image& x, const Image& y, const std::string& where) {
            const double d = maxAbsDifference(x, y), p = psnr(x, y, 1.0);
            if (d > g.worstAbs) g.worstAbs = d, g.worstAbsWhere = where;
            if (p < g.worstPsnr) g.worstPsnr = p, g.worstPsnrWhere = where;
        };
        for (size_t k = 0; k < views.size(); ++k) compare(h->images[k], f.images[k], h->material->name + " " + views[k].name);
        for (size_t p = 0; p < flats.size(); ++p)
            for (size_t l = 0; l < h->levelImages[p].size(); ++l)
                compare(h->levelImages[p][l], f.levelImages[p][l], fmt::format("{} {} level {}", h->material->name, flats[p].name, l));
    }
    return g;
}

std::optional<double> trainingDiskRadius(const Material& material) {
    const nlohmann::json& t = material.training;
    if (!t.is_object() || !t.contains("dataset") || !t["dataset"].is_string()) return std::nullopt;
    const fs::path file = fs::path(t["dataset"].get<std::string>()) / "dataset.json";
    if (!fs::exists(file)) return std::nullopt;  // the training data need not be at hand
    const nlohmann::json d = readJsonFile(file, raiseError<std::runtime_error>);
    const JsonField radius = JsonField(file.string(), raiseError<std::runtime_error>, d).object().child("max_disk_radius");
    if (radius.isNull()) return std::nullopt;  // a dataset that does not record it
    return radius.number(0.0, 1.0);
}

}  // namespace neumip
