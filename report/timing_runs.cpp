#include "report/timing_runs.h"

#include <functional>

namespace neumip {

FrameSeries timeVariants(std::vector<Variant>& variants, const MaterialEntry& first, const Shot& view, const TimingSettings& settings) {
    struct Clocked {
        Renderer* renderer;
        Shot shot;
        ShaderOptions options;
    };
    auto clocked = [&](const Variant& v) {
        Shot s = view;
        s.material = v.material->folder;
        s.width = s.height = settings.size;
        s.offset = v.offset;
        ShaderOptions o = v.options;
        o.foldSceneConstants = o.specialise;
        return Clocked{v.renderer, s, o};
    };
    std::vector<Clocked> items;
    for (const Variant& v : variants) items.push_back(clocked(v));
    Clocked floor{first.half.get(), view, {}};
    floor.shot.material = first.folder;
    floor.shot.width = floor.shot.height = settings.size;
    floor.shot.view = ShotView::Constant;
    floor.options.foldSceneConstants = floor.options.specialise;
    items.push_back(floor);

    std::vector<std::function<double()>> draws;
    for (Clocked& c : items) {
        for (int k = 0; k <= settings.warmup; ++k) c.renderer->draw(c.shot, c.options);  // the first compiles
        draws.push_back([&c] { return c.renderer->draw(c.shot, c.options); });
    }
    std::vector<FrameSeries> series = timeInterleaved(draws, settings.frames);
    for (size_t k = 0; k < variants.size(); ++k) variants[k].timing = std::move(series[k]);
    return series.back();
}

std::vector<SpecialisationScene> timeSpecialisation(const MaterialEntry& m, const Shot& view, const TimingSettings& settings) {
    std::vector<SpecialisationScene> scenes;
    Shot base = view;
    base.material = m.folder;
    base.width = base.height = settings.size;
    auto add = [&](const std::string& name, const std::function<void(Shot&)>& change) {
        Shot s = base;
        change(s);
        scenes.push_back({name, s, {}, {}});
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
    static constexpr ShaderOptions general{.specialise = false}, specialised{.specialise = true, .foldSceneConstants = true};
    Renderer& r = *m.half;
    for (SpecialisationScene& sc : scenes)
        for (int k = 0; k <= settings.warmup; ++k) r.draw(sc.shot, general), r.draw(sc.shot, specialised);
    std::vector<std::function<double()>> draws;
    for (const SpecialisationScene& sc : scenes) {
        draws.push_back([&r, &sc] { return r.draw(sc.shot, general); });
        draws.push_back([&r, &sc] { return r.draw(sc.shot, specialised); });
    }
    const std::vector<FrameSeries> series = timeInterleaved(draws, settings.frames);
    for (size_t k = 0; k < scenes.size(); ++k) {
        scenes[k].general = series[2 * k];
        scenes[k].specialised = series[2 * k + 1];
    }
    return scenes;
}

}  // namespace neumip
