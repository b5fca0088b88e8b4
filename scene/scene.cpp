#include "scene/scene.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "json/field_reader.h"

namespace neumip {
namespace fs = std::filesystem;
using nlohmann::json;

glm::mat4 Camera::view() const { return glm::lookAt(position, target, up); }

glm::mat4 Camera::projection(float aspect) const {
    if (type == Type::Perspective) return glm::perspective(glm::radians(fovDeg), aspect, nearPlane(), farPlane());
    const float h = extent * 0.5f, w = h * aspect;
    return glm::ortho(-w, w, -h, h, nearPlane(), farPlane());
}

// Near/far fitted around the target: the meshes are unit-sized, cameras a few units away.
float Camera::nearPlane() const { return std::max(1e-3f, glm::length(target - position) * 0.01f); }
float Camera::farPlane() const { return glm::length(target - position) * 10.0f + 10.0f; }

namespace {

template <int N>
glm::vec<N, float> vec(const JsonField& v) {
    if (!v.value().is_array() || v.size() != N) v.fail(fmt::format("must be an array of {} numbers", N));
    glm::vec<N, float> out;
    for (int k = 0; k < N; ++k) out[k] = float(v[size_t(k)].number());
    return out;
}

Camera parseCamera(const JsonField& c) {
    Camera cam;
    const std::string type = c.object().has("type") ? c["type"].string() : "perspective";
    if (type == "perspective") {
        c.onlyKeys({"type", "position", "target", "up", "fov_deg"});
        if (auto f = c.find("fov_deg")) cam.fovDeg = float(f->number());
        if (!(cam.fovDeg > 0.1f && cam.fovDeg < 179.0f)) c.child("fov_deg").fail("must be in (0.1, 179)");
    } else if (type == "orthographic") {
        cam.type = Camera::Type::Orthographic;
        c.onlyKeys({"type", "position", "target", "up", "extent"});
        if (auto e = c.find("extent")) cam.extent = float(e->number());
        if (!(cam.extent > 0.0f)) c.child("extent").fail("must be positive");
    } else {
        c.child("type").fail(fmt::format("unknown camera type \"{}\" (perspective, orthographic)", type));
    }
    if (auto v = c.find("position")) cam.position = vec<3>(*v);
    if (auto v = c.find("target")) cam.target = vec<3>(*v);
    if (auto v = c.find("up")) cam.up = vec<3>(*v);
    const glm::vec3 forward = cam.target - cam.position;
    if (glm::length(forward) < 1e-6f) c.child("target").fail("coincides with camera.position");
    if (glm::length(glm::cross(forward, cam.up)) < 1e-6f * glm::length(forward) * std::max(glm::length(cam.up), 1e-30f))
        c.child("up").fail("is zero or parallel to the viewing direction");
    return cam;
}

Light parseLight(const JsonField& l) {
    Light light;
    const std::string type = l.object().has("type") ? l["type"].string() : "directional";
    if (type == "directional") {
        l.onlyKeys({"type", "direction", "intensity"});
        if (auto v = l.find("direction")) {
            const glm::vec3 d = vec<3>(*v);
            if (glm::length(d) < 1e-12f) v->fail("must not be zero");
            light.direction = glm::normalize(d);
        }
    } else if (type == "point") {
        light.type = Light::Type::Point;
        l.onlyKeys({"type", "position", "intensity"});
        if (!l.has("position")) l.child("position").fail("missing (a point light needs a position)");
        light.position = vec<3>(l["position"]);
    } else {
        l.child("type").fail(fmt::format("unknown light type \"{}\" (directional, point)", type));
    }
    if (auto v = l.find("intensity")) light.intensity = float(v->number());
    if (light.intensity < 0.0f || light.intensity > 1e6f) l.child("intensity").fail("must be in [0, 1e6]");
    return light;
}

ShotView parseView(const JsonField& field) {
    const std::string v = field.string();
    if (v == "radiance") return ShotView::Radiance;
    if (v == "level") return ShotView::Level;
    if (v == "offset") return ShotView::Offset;
    if (v == "latent") return ShotView::Latent;
    if (v == "constant") return ShotView::Constant;
    field.fail(fmt::format("unknown view \"{}\" (radiance, level, offset, latent, constant)", v));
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

namespace {

Shot parseShot(const JsonField& o, const fs::path& baseDir) {
    o.onlyKeys({"name", "material", "mode", "mesh", "width", "height", "uv_scale", "uv_offset", "camera", "light", "exposure",
                "offset", "shadow", "view", "latent_channel", "wi", "wo", "level", "background", "output", "frames"});
    Shot s;
    s.material = baseDir / o["material"].string();
    if (auto v = o.find("mode")) {
        const std::string mode = v->string();
        if (mode == "flat") s.mode = ShotMode::Flat;
        else if (mode != "mesh") v->fail(fmt::format("unknown mode \"{}\" (mesh, flat)", mode));
    }
    if (auto v = o.find("mesh")) {
        s.mesh = v->string();
        if (s.mesh != "plane" && s.mesh != "sphere") {
            if (fs::path(s.mesh).extension() != ".obj") v->fail("must be plane, sphere or a path to an .obj file");
            s.mesh = (baseDir / s.mesh).string();
        }
    }
    if (auto v = o.find("width")) s.width = v->integer(0, 16384);
    if (auto v = o.find("height")) s.height = v->integer(0, 16384);
    if (auto v = o.find("uv_scale")) {
        s.uvScale = v->value().is_array() ? vec<2>(*v) : glm::vec2(float(v->number()));
        if (!(std::abs(s.uvScale.x) > 0.0f && std::abs(s.uvScale.y) > 0.0f) || std::abs(s.uvScale.x) > 1e5f ||
            std::abs(s.uvScale.y) > 1e5f)
            v->fail("must be non-zero and at most 1e5 in magnitude");
    }
    if (auto v = o.find("uv_offset")) {
        const glm::vec2 offset = vec<2>(*v);
        if (std::abs(offset.x) > 1e7f || std::abs(offset.y) > 1e7f) v->fail("must be at most 1e7 periods");
        s.uvOffset = glm::dvec2((*v)[size_t(0)].number(), (*v)[size_t(1)].number());
    }
    if (auto v = o.find("camera")) s.camera = parseCamera(*v);
    if (auto v = o.find("light")) s.light = parseLight(*v);
    if (auto v = o.find("exposure")) s.exposure = float(v->number());
    if (std::abs(s.exposure) > 40.0f) o.child("exposure").fail("must be within ±40 stops");
    if (auto v = o.find("offset")) s.offset = v->boolean();
    if (auto v = o.find("shadow")) s.shadow = v->boolean();
    if (auto v = o.find("view")) s.view = parseView(*v);
    if (auto v = o.find("latent_channel")) s.latentChannel = v->integer(0, 15);
    for (const char* key : {"wi", "wo"}) {
        auto v = o.find(key);
        if (!v) continue;
        const glm::vec2 d = vec<2>(*v);
        if (glm::dot(d, d) >= 1.0f) v->fail("x² + y² must be below 1 (a direction above the surface)");
        (std::string(key) == "wi" ? s.wi : s.wo) = d;
    }
    if (auto v = o.find("level")) s.level = float(v->number());
    if (s.level < 0.0f || s.level > 16.0f) o.child("level").fail("must be in [0, 16]");
    if (auto v = o.find("background")) s.background = vec<3>(*v);
    if (auto v = o.find("output")) s.output = baseDir / v->string();
    if (auto v = o.find("frames")) s.frames = v->integer(1, 100000);
    s.name = o.has("name") ? o["name"].string() : s.output.stem().string();
    return s;
}

}  // namespace

Shot parseShot(const json& o, const fs::path& baseDir, const std::string& where) {
    return parseShot(JsonField(where, raiseError<SceneError>, o), baseDir);
}

std::vector<Shot> loadScene(const fs::path& file) {
    const json j = readJsonFile(file, raiseError<SceneError>);
    const JsonField root(file.string(), raiseError<SceneError>, j);
    const fs::path base = file.parent_path();
    std::vector<Shot> shots;
    if (!root.object().has("shots")) {
        shots.push_back(parseShot(root, base));
        return shots;
    }
    root.onlyKeys({"defaults", "shots"});
    const json defaults = root.has("defaults") ? root["defaults"].object().value() : json::object();
    const JsonField list = root["shots"];
    if (list.size() == 0) list.fail("must be a non-empty array");
    for (size_t k = 0; k < list.size(); ++k) {
        json shot = defaults;
        shot.update(list[k].object().value());
        shots.push_back(parseShot(JsonField(file.string(), raiseError<SceneError>, shot, list[k].path()), base));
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
