#include "reference/source.h"

#include <cmath>

#include "imaging/image.h"
#include "json/field_reader.h"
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

double number(const JsonField& object, const char* key, double fallback, double lo, double hi) {
    const auto v = object.find(key);
    return v ? v->number(lo, hi) : fallback;
}

glm::vec3 colour(const JsonField& object, const char* key, glm::vec3 fallback) {
    const auto v = object.find(key);
    if (!v) return fallback;
    if (v->value().is_number()) return glm::vec3(float(v->number(0, 1)));
    if (!v->value().is_array() || v->size() != 3) v->fail("must be a number or [r, g, b]");
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        if (!v->value()[i].is_number()) v->fail("must be a number or [r, g, b]");
        const double x = v->value()[i].get<double>();
        if (!std::isfinite(x) || x < 0.0 || x > 1.0) v->fail("components must be finite and in [0, 1]");
        c[i] = float(x);
    }
    return c;
}

// Reads a texture-space image (top row first, v up) into v-up rows; errors name `key`.
ParameterField readField(const std::filesystem::path& file, const JsonField& key, int expectedSize, int channels) {
    Image image;
    try {
        image = readImage(file);
    } catch (const ImageError& e) {
        key.fail(e.what());
    }
    if (image.width != image.height) key.fail(file.string() + ": must be square, got " + std::to_string(image.width) + " x " + std::to_string(image.height));
    if (expectedSize > 0 && image.width != expectedSize)
        key.fail(file.string() + ": must be " + std::to_string(expectedSize) + " x " + std::to_string(expectedSize) +
                 " like the height image, got " + std::to_string(image.width) + " x " + std::to_string(image.height));
    if (channels == 3 && image.channels < 3 && image.channels != 1) key.fail(file.string() + ": needs 1 or 3 channels");
    ParameterField f;
    f.size = image.width;
    f.channels = (channels == 3 && image.channels >= 3) ? 3 : 1;
    f.texels.resize(size_t(f.size) * f.size * f.channels);
    for (int r = 0; r < f.size; ++r)
        for (int i = 0; i < f.size; ++i)
            for (int c = 0; c < f.channels; ++c) {
                const float x = image.at(i, r, c);
                if (!std::isfinite(x) || x < 0.0f || x > 1.0f)
                    key.fail(file.string() + ": pixel (" + std::to_string(i) + ", " + std::to_string(r) + ") is " + std::to_string(x) + ", must be finite and in [0, 1]");
                f.texels[(size_t(f.size - 1 - r) * f.size + i) * f.channels + c] = x;
            }
    return f;
}

// A number, [r, g, b] (when channels == 3) or an image file name.
ParameterField field(const JsonField& object, const char* key, const std::filesystem::path& baseDir, int expectedSize,
                     int channels, glm::vec3 fallback) {
    const auto v = object.find(key);
    if (!v) return ParameterField::uniform(fallback);
    if (v->value().is_string()) return readField(baseDir / v->string(), *v, expectedSize, channels);
    if (channels == 1) {
        if (!v->value().is_number()) v->fail("must be a number or an image file");
        return ParameterField::uniform(glm::vec3(float(v->number(0, 1))));
    }
    return ParameterField::uniform(colour(object, key, fallback));
}

SurfaceMaterial brdfObject(const JsonField& object, const std::filesystem::path& baseDir, int expectedSize, SurfaceMaterial m) {
    object.onlyKeys({"specular", "f0", "roughness"});
    m.specular = field(object, "specular", baseDir, expectedSize, 1, m.specular.constant);
    m.f0 = field(object, "f0", baseDir, expectedSize, 3, m.f0.constant);
    m.roughness = field(object, "roughness", baseDir, expectedSize, 1, m.roughness.constant);
    if (m.roughness.size == 0 && m.roughness.constant.x < 1e-3f)
        object.child("roughness").fail("must be at least 0.001 (GGX α; a mirror is not supported)");
    return m;
}

}  // namespace

MaterialSource parseSource(const json& object, const std::filesystem::path& baseDir, const std::string& where) {
    const JsonField root(where, raiseError<SourceError>, object);
    MaterialSource source;
    source.description = object;
    source.kind = root.object()["kind"].string();
    source.name = root.has("name") ? root["name"].string() : source.kind;
    if (root.has("description")) root["description"].string();
    if (source.kind == "heightfield") {
        root.onlyKeys({"kind", "name", "description", "height", "height_scale", "albedo", "brdf"});
        const JsonField height = root["height"];
        if (!height.value().is_string()) height.fail("must be an image file name");
        const ParameterField h = readField(baseDir / height.string(), height, 0, 1);
        source.depth = float(root["height_scale"].number(0.0, 16.0));
        Heightfield hf{h.size, h.texels};
        SurfaceMaterial m;
        m.albedo = field(root, "albedo", baseDir, h.size, 3, glm::vec3(1.0f));
        m.specular = ParameterField::uniform(glm::vec3(0.0f));
        if (auto brdf = root.find("brdf")) m = brdfObject(*brdf, baseDir, h.size, m);
        source.materials.push_back(m);
        source.meshes.push_back(heightfieldMesh(hf, source.depth, 0));
    } else if (source.kind == "cliff" || source.kind == "specular") {
        root.onlyKeys({"kind", "name", "description", "resolution", "height_scale", "seed", "roughness", "f0"});
        const int n = int(number(root, "resolution", 512, 4, 4096));
        const uint64_t seed = uint64_t(number(root, "seed", 1, 0, 4294967295.0));
        ProceduralHeightfield p;
        if (source.kind == "cliff") {
            for (const char* key : {"roughness", "f0"})
                if (root.has(key)) root.child(key).fail("only for kind 'specular'");
            source.depth = float(number(root, "height_scale", 0.15, 0.0, 16.0));
            p = makeCliff(n, seed);
        } else {
            source.depth = float(number(root, "height_scale", 0.04, 0.0, 16.0));
            const float roughness = float(number(root, "roughness", 0.12, 1e-3, 1.0));
            p = makeSpecularBumps(n, seed, roughness, colour(root, "f0", {0.95f, 0.64f, 0.54f}));
        }
        source.materials.push_back(p.material);
        source.meshes.push_back(heightfieldMesh(p.field, source.depth, 0));
    } else if (source.kind == "wool" || source.kind == "wool_twisted") {
        WeaveOptions o;
        o.twisted = source.kind == "wool_twisted";
        if (o.twisted)
            root.onlyKeys({"kind", "name", "description", "warp_albedo", "weft_albedo", "backing_albedo", "plies", "twist"});
        else
            root.onlyKeys({"kind", "name", "description", "warp_albedo", "weft_albedo", "backing_albedo"});
        o.warpAlbedo = colour(root, "warp_albedo", o.warpAlbedo);
        o.weftAlbedo = colour(root, "weft_albedo", o.weftAlbedo);
        o.backingAlbedo = colour(root, "backing_albedo", o.backingAlbedo);
        if (o.twisted) {
            const double plies = number(root, "plies", 3, 2, 3);
            const double twist = number(root, "twist", 3, 1, 16);
            if (plies != std::floor(plies)) root.child("plies").fail("must be an integer");
            if (twist != std::floor(twist)) root.child("twist").fail("must be an integer (turns per period, so the yarn tiles)");
            o.plies = int(plies);
            o.twist = int(twist);
        }
        makeWeave(o, source);
    } else {
        root.child("kind").fail("unknown material kind '" + source.kind + "' (heightfield, cliff, specular, wool, wool_twisted)");
    }
    return source;
}

MaterialSource loadSource(const std::filesystem::path& file) {
    const json object = readJsonFile(file, raiseError<SourceError>);
    MaterialSource source = parseSource(object, file.parent_path(), file.string());
    source.file = file;
    if (!object.contains("name")) source.name = file.stem().string();
    return source;
}

}  // namespace neumip::reference
