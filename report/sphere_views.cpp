#include "report/sphere_views.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "imaging/tonemap.h"

namespace neumip {

namespace fs = std::filesystem;

void checkSphereViews(const std::vector<Shot>& views, const std::string& file) {
    for (const Shot& s : views)
        if (s.mode != ShotMode::Mesh || s.mesh != "sphere" || s.name.rfind("sphere_", 0) != 0)
            throw std::runtime_error(fmt::format("{}: shot '{}' is not a mesh shot of the sphere named sphere_*", file, s.name));
}

SphereReferences renderSphereReferences(const std::vector<std::unique_ptr<MaterialEntry>>& materials, const std::vector<Shot>& views,
                                        ReferenceCache& cache, bool noiseFloor) {
    SphereReferences r;
    for (const auto& m : materials) {
        if (r.views.count(m->panel)) continue;
        auto& images = r.views[m->panel];
        for (const Shot& v : views) {
            Shot s = v;
            s.material = m->folder;
            images.push_back(cache.render(s, 1));
            if (noiseFloor) {
                r.views2[m->panel].push_back(cache.render(s, 2));
                r.noise[m->panel].push_back(measureMaskedError(r.views2[m->panel].back(), images.back(), s.exposure));
            }
        }
    }
    return r;
}

void evaluateSphereViews(Variant& v, const std::vector<Shot>& views, const SphereReferences& references) {
    const MaterialEntry& m = *v.material;
    for (size_t k = 0; k < views.size(); ++k) {
        Shot s = views[k];
        s.material = m.folder;
        s.offset = v.offset;
        v.renderer->draw(s, v.options);  // the renderer path of the plane views
        v.sphereImages.push_back(v.renderer->readback());
        v.spheres.push_back(measureMaskedError(v.sphereImages.back(), references.views.at(m.panel)[k], s.exposure));
    }
}

MaskedErrorMeasures mean(const std::vector<MaskedErrorMeasures>& values) {
    MaskedErrorMeasures m;
    std::vector<ErrorMeasures> errors;
    for (const MaskedErrorMeasures& v : values) {
        errors.push_back(v.error);
        m.pixels += v.pixels;
        m.ssimWindows += v.ssimWindows;
    }
    m.error = mean(errors);
    return m;
}

std::vector<std::string> writeSpherePictures(const fs::path& folder, const std::vector<std::unique_ptr<MaterialEntry>>& materials,
                                             const std::vector<Variant>& variants, const std::vector<Shot>& views,
                                             const SphereReferences& references) {
    std::vector<std::string> pictures;
    fs::create_directories(folder / "images");
    for (const auto& m : materials) {
        if (!m->classic) continue;  // the panel's first material, the one trained from its source
        for (size_t k = 0; k < views.size(); ++k) {
            const Image& reference = references.views.at(m->panel)[k];
            std::vector<const Image*> row{&reference};
            const Variant* neumip = nullptr;
            for (const VariantInfo& info : kVariants)
                if (info.detailed)
                    if (const Variant* v = findVariant(variants, m.get(), info.kind)) {
                        row.push_back(&v->sphereImages[k]);
                        if (info.kind == VariantKind::NeuMip) neumip = v;
                    }
            const int w = reference.width, h = reference.height;
            Image mosaic(w * int(row.size() + 1), h, 3);
            for (size_t c = 0; c < row.size(); ++c) {
                const Image shown = toneMap(*row[c], views[k].exposure);
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x)
                        for (int ch = 0; ch < 3; ++ch) mosaic.at(int(c) * w + x, y, ch) = shown.at(x, y, ch);
            }
            // Last: the compared pixels (both alphas 1) of NeuMIP's render, white; grey where only one alpha is 1.
            if (neumip) {
                const std::vector<uint8_t> mask = fullCoverageMask(neumip->sphereImages[k], reference);
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) {
                        const size_t p = size_t(y) * w + x;
                        const bool a = neumip->sphereImages[k].at(x, y, 3) >= kFullCoverage, b = reference.at(x, y, 3) >= kFullCoverage;
                        const float value = mask[p] ? 1.0f : (a || b) ? 0.35f : 0.0f;
                        for (int ch = 0; ch < 3; ++ch) mosaic.at(int(row.size()) * w + x, y, ch) = value;
                    }
            }
            const std::string file = fmt::format("images/{}_{}.png", m->panel, views[k].name);
            writeImage(folder / file, mosaic);
            pictures.push_back(file);
        }
    }
    return pictures;
}

}  // namespace neumip
