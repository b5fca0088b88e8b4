#include "reference/source.h"

#include <cmath>
#include <fstream>
#include <set>

#include "imaging/image.h"
#include "reference/heightfield.h"
#include "reference/procedural_heightfields.h"
#include "reference/woven_yarn.h"

namespace neumip::reference {

glm::vec3 ParameterField::at(glm::vec2 uv) const {
    if (size == 0) return constant;
    // Bilinear between texel centres (i + 0.5) / N, wrapping around the period.
    const float fx = uv.x * size - 0.5f, fy = uv.y * size - 0.5f;
    const float x0 = std::floor(fx), y0 = std::floor(fy);
    const float tx = fx - x0, ty = fy - y0;
    auto wrap = [this](int i) { return ((i % size) + size) % size; };
    const int i0 = wrap(int(x0)), i1 = wrap(int(x0) + 1), j0 = wrap(int(y0)), j1 = wrap(int(y0) + 1);
    auto texel = [&](int i, int j) {
        const float* p = &texels[(size_t(j) * size + i) * channels];
        return channels == 1 ? glm::vec3(p[0]) : glm::vec3(p[0], p[1], p[2]);
    };
    return glm::mix(glm::mix(texel(i0, j0), texel(i1, j0), tx), glm::mix(texel(i0, j1), texel(i1, j1), tx), ty);
}

BrdfParameters SurfaceMaterial::at(glm::vec2 uv) const {
    BrdfParameters p;
    p.albedo = albedo.at(uv);
    p.specular = specular.at(uv).x;
    p.f0 = f0.at(uv);
    p.roughness = roughness.at(uv).x;
    return p;
}

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& field, const std::string& message) {
    throw SourceError(where + ": field '" + field + "': " + message);
}

void checkKeys(const json& object, const std::set<std::string>& allowed, const std::string& where) {
    for (const auto& [key, value] : object.items())
        if (!allowed.count(key)) fail(where, key, "unknown key (a typo must not fall back to a default)");
}

double number(const json& object, const std::string& key, const std::string& where, double fallback,
              double lo, double hi) {
    if (!object.contains(key)) return fallback;
    const json& v = object.at(key);
    if (!v.is_number()) fail(where, key, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(where, key, "must be finite");
    if (x < lo || x > hi) fail(where, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(x));
    return x;
}

double requiredNumber(const json& object, const std::string& key, const std::string& where, double lo, double hi) {
    if (!object.contains(key)) fail(where, key, "missing");
    return number(object, key, where, 0.0, lo, hi);
}

glm::vec3 colour(const json& object, const std::string& key, const std::string& where, glm::vec3 fallback) {
    if (!object.contains(key)) return fallback;
    const json& v = object.at(key);
    if (v.is_number()) return glm::vec3(float(number(object, key, where, 0, 0, 1)));
    if (!v.is_array() || v.size() != 3) fail(where, key, "must be a number or [r, g, b]");
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        if (!v[i].is_number()) fail(where, key, "must be a number or [r, g, b]");
        const double x = v[i].get<double>();
        if (!std::isfinite(x) || x < 0.0 || x > 1.0) fail(where, key, "components must be finite and in [0, 1]");
        c[i] = float(x);
    }
    return c;
}

// Reads a texture-space image (top row first, v up) into v-up rows.
ParameterField readField(const std::filesystem::path& file, const std::string& where, const std::string& key,
                         int expectedSize, int channels) {
    Image image;
    try {
        image = readImage(file);
    } catch (const ImageError& e) {
        fail(where, key, e.what());
    }
    if (image.width != image.height) fail(where, key, file.string() + ": must be square, got " + std::to_string(image.width) + " x " + std::to_string(image.height));
    if (expectedSize > 0 && image.width != expectedSize)
        fail(where, key, file.string() + ": must be " + std::to_string(expectedSize) + " x " + std::to_string(expectedSize) +
                             " like the height image, got " + std::to_string(image.width) + " x " + std::to_string(image.height));
    if (channels == 3 && image.channels < 3 && image.channels != 1)
        fail(where, key, file.string() + ": needs 1 or 3 channels");
    ParameterField f;
    f.size = image.width;
    f.channels = (channels == 3 && image.channels >= 3) ? 3 : 1;
    f.texels.resize(size_t(f.size) * f.size * f.channels);
    for (int r = 0; r < f.size; ++r)
        for (int i = 0; i < f.size; ++i)
            for (int c = 0; c < f.channels; ++c) {
                const float x = image.at(i, r, c);
                if (!std::isfinite(x) || x < 0.0f || x > 1.0f)
                    fail(where, key, file.string() + ": pixel (" + std::to_string(i) + ", " + std::to_string(r) + ") is " + std::to_string(x) + ", must be finite and in [0, 1]");
                f.texels[(size_t(f.size - 1 - r) * f.size + i) * f.channels + c] = x;
            }
    return f;
}

// A number, [r, g, b] (when channels == 3) or an image file name.
ParameterField field(const json& object, const std::string& key, const std::string& where,
                     const std::filesystem::path& baseDir, int expectedSize, int channels, glm::vec3 fallback) {
    if (!object.contains(key)) return ParameterField::uniform(fallback);
    const json& v = object.at(key);
    if (v.is_string()) return readField(baseDir / v.get<std::string>(), where, key, expectedSize, channels);
    if (channels == 1) {
        if (!v.is_number()) fail(where, key, "must be a number or an image file");
        return ParameterField::uniform(glm::vec3(float(number(object, key, where, 0, 0, 1))));
    }
    return ParameterField::uniform(colour(object, key, where, fallback));
}

SurfaceMaterial brdfObject(const json& object, const std::string& where, const std::filesystem::path& baseDir,
                           int expectedSize, SurfaceMaterial m) {
    if (!object.is_object()) fail(where, "brdf", "must be an object");
    const std::string w = where + ": brdf";
    checkKeys(object, {"specular", "f0", "roughness"}, w);
    m.specular = field(object, "specular", w, baseDir, expectedSize, 1, m.specular.constant);
    m.f0 = field(object, "f0", w, baseDir, expectedSize, 3, m.f0.constant);
    m.roughness = field(object, "roughness", w, baseDir, expectedSize, 1, m.roughness.constant);
    if (m.roughness.size == 0 && m.roughness.constant.x < 1e-3f) fail(w, "roughness", "must be at least 0.001 (GGX α; a mirror is not supported)");
    return m;
}

std::string stringKey(const json& object, const std::string& key, const std::string& where, const std::string& fallback) {
    if (!object.contains(key)) return fallback;
    if (!object.at(key).is_string()) fail(where, key, "must be a string");
    return object.at(key).get<std::string>();
}

}  // namespace

MaterialSource parseSource(const json& object, const std::filesystem::path& baseDir, const std::string& where) {
    if (!object.is_object()) throw SourceError(where + ": a material source must be a JSON object");
    MaterialSource source;
    source.description = object;
    if (!object.contains("kind")) fail(where, "kind", "missing");
    source.kind = stringKey(object, "kind", where, "");
    source.name = stringKey(object, "name", where, source.kind);
    const std::set<std::string> common{"kind", "name", "description"};
    auto allow = [&](std::set<std::string> extra) {
        extra.insert(common.begin(), common.end());
        checkKeys(object, extra, where);
    };
    if (source.kind == "heightfield") {
        allow({"height", "height_scale", "albedo", "brdf"});
        if (!object.contains("height")) fail(where, "height", "missing");
        if (!object.at("height").is_string()) fail(where, "height", "must be an image file name");
        const ParameterField h = readField(baseDir / object.at("height").get<std::string>(), where, "height", 0, 1);
        source.depth = float(requiredNumber(object, "height_scale", where, 0.0, 16.0));
        Heightfield hf{h.size, h.texels};
        SurfaceMaterial m;
        m.albedo = field(object, "albedo", where, baseDir, h.size, 3, glm::vec3(1.0f));
        m.specular = ParameterField::uniform(glm::vec3(0.0f));
        if (object.contains("brdf")) m = brdfObject(object.at("brdf"), where, baseDir, h.size, m);
        source.materials.push_back(m);
        source.meshes.push_back(heightfieldMesh(hf, source.depth, 0));
    } else if (source.kind == "cliff" || source.kind == "specular") {
        allow({"resolution", "height_scale", "seed", "roughness", "f0"});
        const int n = int(number(object, "resolution", where, 512, 4, 4096));
        const uint64_t seed = uint64_t(number(object, "seed", where, 1, 0, 4294967295.0));
        ProceduralHeightfield p;
        if (source.kind == "cliff") {
            if (object.contains("roughness") || object.contains("f0")) fail(where, object.contains("f0") ? "f0" : "roughness", "only for kind 'specular'");
            source.depth = float(number(object, "height_scale", where, 0.15, 0.0, 16.0));
            p = makeCliff(n, seed);
        } else {
            source.depth = float(number(object, "height_scale", where, 0.04, 0.0, 16.0));
            const float roughness = float(number(object, "roughness", where, 0.12, 1e-3, 1.0));
            p = makeSpecularBumps(n, seed, roughness, colour(object, "f0", where, {0.95f, 0.64f, 0.54f}));
        }
        source.materials.push_back(p.material);
        source.meshes.push_back(heightfieldMesh(p.field, source.depth, 0));
    } else if (source.kind == "wool" || source.kind == "wool_twisted") {
        WeaveOptions o;
        o.twisted = source.kind == "wool_twisted";
        allow(o.twisted ? std::set<std::string>{"warp_albedo", "weft_albedo", "backing_albedo", "plies", "twist"}
                        : std::set<std::string>{"warp_albedo", "weft_albedo", "backing_albedo"});
        o.warpAlbedo = colour(object, "warp_albedo", where, o.warpAlbedo);
        o.weftAlbedo = colour(object, "weft_albedo", where, o.weftAlbedo);
        o.backingAlbedo = colour(object, "backing_albedo", where, o.backingAlbedo);
        if (o.twisted) {
            const double plies = number(object, "plies", where, 3, 2, 3);
            const double twist = number(object, "twist", where, 3, 1, 16);
            if (plies != std::floor(plies)) fail(where, "plies", "must be an integer");
            if (twist != std::floor(twist)) fail(where, "twist", "must be an integer (turns per period, so the yarn tiles)");
            o.plies = int(plies);
            o.twist = int(twist);
        }
        makeWeave(o, source);
    } else {
        fail(where, "kind", "unknown material kind '" + source.kind + "' (heightfield, cliff, specular, wool, wool_twisted)");
    }
    return source;
}

MaterialSource loadSource(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw SourceError(file.string() + ": cannot open material source");
    json object;
    try {
        object = json::parse(in);
    } catch (const json::exception& e) {
        throw SourceError(file.string() + ": not valid JSON: " + e.what());
    }
    MaterialSource source = parseSource(object, file.parent_path(), file.string());
    source.file = file;
    if (!object.contains("name")) source.name = file.stem().string();
    return source;
}

}  // namespace neumip::reference
