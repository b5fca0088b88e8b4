#include "scene/scene.h"

#include <cmath>
#include <fstream>
#include <set>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

namespace neumip {
namespace fs = std::filesystem;
using nlohmann::json;

glm::mat4 Camera::view() const { return glm::lookAt(position, target, up); }

glm::mat4 Camera::projection(float aspect) const {
    // Near/far fitted around the target: the meshes are unit-sized, cameras a few units away.
    const float distance = glm::length(target - position);
    const float nearPlane = std::max(1e-3f, distance * 0.01f), farPlane = distance * 10.0f + 10.0f;
    if (type == Type::Perspective) return glm::perspective(glm::radians(fovDeg), aspect, nearPlane, farPlane);
    const float h = extent * 0.5f, w = h * aspect;
    return glm::ortho(-w, w, -h, h, nearPlane, farPlane);
}

namespace {

struct Reader {
    std::string where;
    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw SceneError(fmt::format("{}: \"{}\": {}", where, key, what));
    }
    void onlyKeys(const json& o, const std::set<std::string>& allowed, const std::string& prefix) const {
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!allowed.count(it.key())) fail(prefix + it.key(), "unknown key");
    }
    float number(const json& v, const std::string& key) const {
        if (!v.is_number()) fail(key, "must be a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(key, "must be finite");
        return float(d);
    }
    int integer(const json& v, const std::string& key, int lo, int hi) const {
        if (!v.is_number_integer()) fail(key, "must be an integer");
        const int i = v.get<int>();
        if (i < lo || i > hi) fail(key, fmt::format("{} is outside {}..{}", i, lo, hi));
        return i;
    }
    template <int N>
    glm::vec<N, float> vec(const json& v, const std::string& key) const {
        if (!v.is_array() || v.size() != N) fail(key, fmt::format("must be an array of {} numbers", N));
        glm::vec<N, float> out;
        for (int k = 0; k < N; ++k) out[k] = number(v[k], fmt::format("{}[{}]", key, k));
        return out;
    }
    bool boolean(const json& v, const std::string& key) const {
        if (!v.is_boolean()) fail(key, "must be true or false");
        return v.get<bool>();
    }
    std::string string(const json& v, const std::string& key) const {
        if (!v.is_string()) fail(key, "must be a string");
        return v.get<std::string>();
    }
};

Camera parseCamera(const json& c, const Reader& r) {
    if (!c.is_object()) r.fail("camera", "must be an object");
    Camera cam;
    const std::string type = c.contains("type") ? r.string(c["type"], "camera.type") : "perspective";
    if (type == "perspective") {
        r.onlyKeys(c, {"type", "position", "target", "up", "fov_deg"}, "camera.");
        if (c.contains("fov_deg")) cam.fovDeg = r.number(c["fov_deg"], "camera.fov_deg");
        if (!(cam.fovDeg > 0.1f && cam.fovDeg < 179.0f)) r.fail("camera.fov_deg", "must be in (0.1, 179)");
    } else if (type == "orthographic") {
        cam.type = Camera::Type::Orthographic;
        r.onlyKeys(c, {"type", "position", "target", "up", "extent"}, "camera.");
        if (c.contains("extent")) cam.extent = r.number(c["extent"], "camera.extent");
        if (!(cam.extent > 0.0f)) r.fail("camera.extent", "must be positive");
    } else {
        r.fail("camera.type", fmt::format("unknown camera type \"{}\" (perspective, orthographic)", type));
    }
    if (c.contains("position")) cam.position = r.vec<3>(c["position"], "camera.position");
    if (c.contains("target")) cam.target = r.vec<3>(c["target"], "camera.target");
    if (c.contains("up")) cam.up = r.vec<3>(c["up"], "camera.up");
    const glm::vec3 forward = cam.target - cam.position;
    if (glm::length(forward) < 1e-6f) r.fail("camera.target", "coincides with camera.position");
    if (glm::length(glm::cross(forward, cam.up)) < 1e-6f * glm::length(forward) * std::max(glm::length(cam.up), 1e-30f))
        r.fail("camera.up", "is zero or parallel to the viewing direction");
    return cam;
}

Light parseLight(const json& l, const Reader& r) {
    if (!l.is_object()) r.fail("light", "must be an object");
    Light light;
    const std::string type = l.contains("type") ? r.string(l["type"], "light.type") : "directional";
    if (type == "directional") {
        r.onlyKeys(l, {"type", "direction", "intensity"}, "light.");
        if (l.contains("direction")) {
            const glm::vec3 d = r.vec<3>(l["direction"], "light.direction");
            if (glm::length(d) < 1e-12f) r.fail("light.direction", "must not be zero");
            light.direction = glm::normalize(d);
        }
    } else if (type == "point") {
        light.type = Light::Type::Point;
        r.onlyKeys(l, {"type", "position", "intensity"}, "light.");
        if (!l.contains("position")) r.fail("light.position", "missing (a point light needs a position)");
        light.position = r.vec<3>(l["position"], "light.position");
    } else {
        r.fail("light.type", fmt::format("unknown light type \"{}\" (directional, point)", type));
    }
    if (l.contains("intensity")) light.intensity = r.number(l["intensity"], "light.intensity");
    if (light.intensity < 0.0f || light.intensity > 1e6f) r.fail("light.intensity", "must be in [0, 1e6]");
    return light;
}

ShotView parseView(const std::string& v, const Reader& r) {
    if (v == "radiance") return ShotView::Radiance;
    if (v == "level") return ShotView::Level;
    if (v == "offset") return ShotView::Offset;
    if (v == "latent") return ShotView::Latent;
    if (v == "constant") return ShotView::Constant;
    r.fail("view", fmt::format("unknown view \"{}\" (radiance, level, offset, latent, constant)", v));
}

const char* viewName(ShotView v) {
    switch (v) {
        case ShotView::Level: return "level";
        case ShotView::Offset: return "offset";
        case ShotView::Latent: return "latent";
        case ShotView::Constant: return "constant";
        default: return "radiance";
    }
}

json vecJson(glm::vec3 v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

Shot parseShot(const json& o, const fs::path& baseDir, const std::string& where) {
    const Reader r{where};
    if (!o.is_object()) throw SceneError(where + ": a shot must be a JSON object");
    r.onlyKeys(o, {"name", "material", "mode", "mesh", "width", "height", "uv_scale", "uv_offset", "camera", "light", "exposure",
                   "offset", "shadow", "view", "latent_channel", "wi", "wo", "level", "background", "output", "frames"},
               "");
    Shot s;
    if (!o.contains("material")) r.fail("material", "missing");
    s.material = baseDir / r.string(o["material"], "material");
    if (o.contains("mode")) {
        const std::string mode = r.string(o["mode"], "mode");
        if (mode == "flat") s.mode = ShotMode::Flat;
        else if (mode != "mesh") r.fail("mode", fmt::format("unknown mode \"{}\" (mesh, flat)", mode));
    }
    if (o.contains("mesh")) {
        s.mesh = r.string(o["mesh"], "mesh");
        if (s.mesh != "plane" && s.mesh != "sphere") {
            if (fs::path(s.mesh).extension() != ".obj") r.fail("mesh", "must be plane, sphere or a path to an .obj file");
            s.mesh = (baseDir / s.mesh).string();
        }
    }
    if (o.contains("width")) s.width = r.integer(o["width"], "width", 0, 16384);
    if (o.contains("height")) s.height = r.integer(o["height"], "height", 0, 16384);
    if (o.contains("uv_scale")) {
        const json& v = o["uv_scale"];
        s.uvScale = v.is_array() ? r.vec<2>(v, "uv_scale") : glm::vec2(r.number(v, "uv_scale"));
        if (!(std::abs(s.uvScale.x) > 0.0f && std::abs(s.uvScale.y) > 0.0f) || std::abs(s.uvScale.x) > 1e5f ||
            std::abs(s.uvScale.y) > 1e5f)
            r.fail("uv_scale", "must be non-zero and at most 1e5 in magnitude");
    }
    if (o.contains("uv_offset")) {
        const glm::vec2 offset = r.vec<2>(o["uv_offset"], "uv_offset");
        if (std::abs(offset.x) > 1e7f || std::abs(offset.y) > 1e7f) r.fail("uv_offset", "must be at most 1e7 periods");
        s.uvOffset = glm::dvec2(o["uv_offset"][0].get<double>(), o["uv_offset"][1].get<double>());
    }
    if (o.contains("camera")) s.camera = parseCamera(o["camera"], r);
    if (o.contains("light")) s.light = parseLight(o["light"], r);
    if (o.contains("exposure")) s.exposure = r.number(o["exposure"], "exposure");
    if (std::abs(s.exposure) > 40.0f) r.fail("exposure", "must be within ±40 stops");
    if (o.contains("offset")) s.offset = r.boolean(o["offset"], "offset");
    if (o.contains("shadow")) s.shadow = r.boolean(o["shadow"], "shadow");
    if (o.contains("view")) s.view = parseView(r.string(o["view"], "view"), r);
    if (o.contains("latent_channel")) s.latentChannel = r.integer(o["latent_channel"], "latent_channel", 0, 15);
    for (const char* key : {"wi", "wo"}) {
        if (!o.contains(key)) continue;
        const glm::vec2 d = r.vec<2>(o[key], key);
        if (glm::dot(d, d) >= 1.0f) r.fail(key, "x² + y² must be below 1 (a direction above the surface)");
        (std::string(key) == "wi" ? s.wi : s.wo) = d;
    }
    if (o.contains("level")) s.level = r.number(o["level"], "level");
    if (s.level < 0.0f || s.level > 16.0f) r.fail("level", "must be in [0, 16]");
    if (o.contains("background")) s.background = r.vec<3>(o["background"], "background");
    if (o.contains("output")) s.output = baseDir / r.string(o["output"], "output");
    if (o.contains("frames")) s.frames = r.integer(o["frames"], "frames", 1, 100000);
    s.name = o.contains("name") ? r.string(o["name"], "name") : s.output.stem().string();
    return s;
}

std::vector<Shot> loadScene(const fs::path& file) {
    std::ifstream stream(file);
    if (!stream) throw SceneError(file.string() + ": scene file not found");
    json j;
    try {
        j = json::parse(stream);
    } catch (const json::parse_error& e) {
        throw SceneError(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
    }
    const fs::path base = file.parent_path();
    std::vector<Shot> shots;
    if (!j.is_object()) throw SceneError(file.string() + ": a scene must be a JSON object");
    if (!j.contains("shots")) {
        shots.push_back(parseShot(j, base, file.string()));
        return shots;
    }
    for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "shots" && it.key() != "defaults")
            throw SceneError(fmt::format("{}: \"{}\": unknown key (a scene with shots has only defaults and shots)",
                                         file.string(), it.key()));
    const json defaults = j.value("defaults", json::object());
    if (!defaults.is_object()) throw SceneError(file.string() + ": \"defaults\" must be an object");
    if (!j["shots"].is_array() || j["shots"].empty()) throw SceneError(file.string() + ": \"shots\" must be a non-empty array");
    for (size_t k = 0; k < j["shots"].size(); ++k) {
        json shot = defaults;
        if (!j["shots"][k].is_object()) throw SceneError(fmt::format("{}: shots[{}]: must be an object", file.string(), k));
        shot.update(j["shots"][k]);
        shots.push_back(parseShot(shot, base, fmt::format("{}: shots[{}]", file.string(), k)));
    }
    return shots;
}

json Shot::toJson(const fs::path& relativeTo) const {
    auto rel = [&](const fs::path& p) { return fs::relative(p, relativeTo).generic_string(); };
    json j = {{"name", name}, {"material", rel(material)}, {"width", width}, {"height", height},
              {"uv_scale", json::array({uvScale.x, uvScale.y})}, {"uv_offset", json::array({uvOffset.x, uvOffset.y})}, {"exposure", exposure}, {"offset", offset},
              {"shadow", shadow}, {"view", viewName(view)}, {"background", vecJson(background)}, {"frames", frames}};
    if (mode == ShotMode::Flat) {
        j["mode"] = "flat";
        j["wi"] = {wi.x, wi.y};
        j["wo"] = {wo.x, wo.y};
        j["level"] = level;
    } else {
        j["mesh"] = (mesh == "plane" || mesh == "sphere") ? mesh : rel(mesh);
        json cam = {{"position", vecJson(camera.position)}, {"target", vecJson(camera.target)}, {"up", vecJson(camera.up)}};
        if (camera.type == Camera::Type::Perspective) {
            cam["type"] = "perspective";
            cam["fov_deg"] = camera.fovDeg;
        } else {
            cam["type"] = "orthographic";
            cam["extent"] = camera.extent;
        }
        j["camera"] = cam;
        if (light.type == Light::Type::Directional)
            j["light"] = {{"type", "directional"}, {"direction", vecJson(light.direction)}, {"intensity", light.intensity}};
        else
            j["light"] = {{"type", "point"}, {"position", vecJson(light.position)}, {"intensity", light.intensity}};
    }
    if (view == ShotView::Latent) j["latent_channel"] = latentChannel;
    if (!output.empty()) j["output"] = rel(output);
    return j;
}

}  // namespace neumip
