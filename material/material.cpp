#include "material/material.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "material/texture_io.h"

namespace neumip {
namespace fs = std::filesystem;
using nlohmann::json;

int Mlp::multiplyAdds() const {
    int n = 0;
    for (const DenseLayer& l : layers) n += l.inputs * l.outputs;
    return n;
}

namespace {

// Field access that names the file and the JSON path of whatever is wrong.
struct Fields {
    std::string file;
    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw MaterialError(fmt::format("{}: field \"{}\": {}", file, path, what));
    }
    const json& get(const json& object, const std::string& parent, const char* key) const {
        const std::string path = parent.empty() ? key : parent + "." + key;
        if (!object.is_object()) fail(parent, "must be an object");
        auto it = object.find(key);
        if (it == object.end()) fail(path, "missing");
        return *it;
    }
    // Refuses keys the format does not have (a misspelt key would otherwise be ignored).
    void onlyKeys(const json& object, const std::string& parent, std::initializer_list<const char*> known) const {
        if (!object.is_object()) fail(parent, "must be an object");
        for (auto it = object.begin(); it != object.end(); ++it) {
            bool found = false;
            for (const char* k : known) found = found || it.key() == k;
            if (!found) fail(parent.empty() ? it.key() : parent + "." + it.key(), "unknown key");
        }
    }
    int integer(const json& object, const std::string& parent, const char* key) const {
        const json& v = get(object, parent, key);
        if (!v.is_number_integer()) fail(parent.empty() ? key : parent + "." + key, "must be an integer");
        return v.get<int>();
    }
    float number(const json& object, const std::string& parent, const char* key) const {
        const json& v = get(object, parent, key);
        const std::string path = parent.empty() ? key : parent + "." + key;
        if (!v.is_number()) fail(path, "must be a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(path, "must be finite");
        return float(d);
    }
    std::string string(const json& object, const std::string& parent, const char* key) const {
        const json& v = get(object, parent, key);
        if (!v.is_string()) fail(parent.empty() ? key : parent + "." + key, "must be a string");
        return v.get<std::string>();
    }
    std::vector<float> numbers(const json& v, const std::string& path) const {
        if (!v.is_array()) fail(path, "must be an array of numbers");
        std::vector<float> out;
        out.reserve(v.size());
        for (size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_number()) fail(fmt::format("{}[{}]", path, i), "must be a number");
            const double d = v[i].get<double>();
            if (!std::isfinite(d)) fail(fmt::format("{}[{}]", path, i), "is NaN or infinite");
            out.push_back(float(d));
        }
        return out;
    }
    Mlp network(const json& v, const std::string& path) const {
        if (!v.is_array() || v.empty()) fail(path, "must be a non-empty list of layers");
        Mlp mlp;
        for (size_t k = 0; k < v.size(); ++k) {
            const std::string lp = fmt::format("{}[{}]", path, k);
            const json& w = get(v[k], lp, "weight");
            if (!w.is_array() || w.empty()) fail(lp + ".weight", "must be a non-empty list of rows");
            DenseLayer layer;
            layer.outputs = int(w.size());
            for (size_t o = 0; o < w.size(); ++o) {
                std::vector<float> row = numbers(w[o], fmt::format("{}.weight[{}]", lp, o));
                if (o == 0) layer.inputs = int(row.size());
                if (int(row.size()) != layer.inputs || row.empty())
                    fail(fmt::format("{}.weight[{}]", lp, o), fmt::format("has {} columns, row 0 has {}", row.size(), layer.inputs));
                layer.weight.insert(layer.weight.end(), row.begin(), row.end());
            }
            layer.bias = numbers(get(v[k], lp, "bias"), lp + ".bias");
            if (int(layer.bias.size()) != layer.outputs)
                fail(lp + ".bias", fmt::format("has {} values, the weight has {} rows", layer.bias.size(), layer.outputs));
            if (!mlp.layers.empty() && mlp.layers.back().outputs != layer.inputs)
                fail(lp + ".weight", fmt::format("takes {} inputs, the previous layer gives {}", layer.inputs,
                                                 mlp.layers.back().outputs));
            mlp.layers.push_back(std::move(layer));
        }
        return mlp;
    }
};

bool isPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

// Reads a latent texture file and checks it against its JSON description.
LatentPyramid readPyramid(const fs::path& folder, const json& desc, const std::string& key, const Fields& f) {
    const fs::path file = folder / f.string(desc, key, "file");
    LatentPyramid p;
    p.resolution = f.integer(desc, key, "resolution");
    const int levels = f.integer(desc, key, "levels");
    p.channels = f.integer(desc, key, "channels");
    if (!isPowerOfTwo(p.resolution)) f.fail(key + ".resolution", fmt::format("{} is not a power of two", p.resolution));
    if (levels < 1 || (p.resolution >> (levels - 1)) < 1)
        f.fail(key + ".levels", fmt::format("{} levels do not fit resolution {}", levels, p.resolution));
    if (p.channels < 1 || p.channels > layout::kMaxLatentChannels)
        f.fail(key + ".channels", fmt::format("{} is not in 1..{}", p.channels, layout::kMaxLatentChannels));
    std::vector<Texture> mips = readMipmappedExr(file);
    if (int(mips.size()) < levels)
        throw MaterialError(fmt::format("{}: has {} MIP levels, field \"{}.levels\" says {}", file.string(), mips.size(), key, levels));
    mips.resize(levels);
    for (int s = 0; s < levels; ++s) {
        const Texture& t = mips[s];
        if (t.size != (p.resolution >> s))
            throw MaterialError(fmt::format("{}: MIP level {} is {} texels, field \"{}.resolution\" {} implies {}",
                                            file.string(), s, t.size, key, p.resolution, p.resolution >> s));
        if (t.channels != p.channels)
            throw MaterialError(fmt::format("{}: has {} channels, field \"{}.channels\" says {}", file.string(),
                                            t.channels, key, p.channels));
        for (size_t k = 0; k < t.texels.size(); ++k)
            if (!std::isfinite(t.texels[k]))
                throw MaterialError(fmt::format("{}: MIP level {} texel {} channel {} is NaN or infinite", file.string(), s,
                                                k / t.channels, k % t.channels));
    }
    p.levels = std::move(mips);
    return p;
}

json networkJson(const Mlp& mlp) {
    json layers = json::array();
    for (const DenseLayer& l : mlp.layers) {
        json rows = json::array();
        for (int o = 0; o < l.outputs; ++o)
            rows.push_back(std::vector<float>(l.weight.begin() + size_t(o) * l.inputs, l.weight.begin() + size_t(o + 1) * l.inputs));
        layers.push_back({{"weight", rows}, {"bias", l.bias}});
    }
    return layers;
}

}  // namespace

void validateMaterial(const Material& m, const std::string& where) {
    auto fail = [&](const std::string& field, const std::string& what) {
        throw MaterialError(fmt::format("{}: field \"{}\": {}", where, field, what));
    };
    if (!(m.baseRadius > 0.0f) || !std::isfinite(m.baseRadius)) fail("base_radius", "must be a positive finite number");
    const int c = m.pyramid.channels;
    if (c < 1 || c > layout::kMaxLatentChannels)
        fail("pyramid.channels", fmt::format("{} is not in 1..{}", c, layout::kMaxLatentChannels));
    const int directions = m.decoderLayout.directionValues();
    if (directions == 0) fail("decoder.inputs", "names no direction");
    if (m.decoder.inputs() != m.decoderLayout.inputs(c))
        fail("decoder.network[0].weight", fmt::format("takes {} inputs, the decoder needs {} direction values + {} channels = {}",
                                                      m.decoder.inputs(), directions, c, m.decoderLayout.inputs(c)));
    if (m.decoder.outputs() != layout::headOutputs(m.head))
        fail("decoder.network", fmt::format("gives {} outputs, head \"{}\" needs {}", m.decoder.outputs(),
                                            layout::headName(m.head), layout::headOutputs(m.head)));
    if (m.offset) {
        const int c_off = m.offset->texture.channels;
        if (c_off < 1 || c_off > layout::kMaxLatentChannels)
            fail("offset.channels", fmt::format("{} is not in 1..{}", c_off, layout::kMaxLatentChannels));
        if (m.offset->network.inputs() != c_off + layout::kOffsetDirectionValues)
            fail("offset.network[0].weight", fmt::format("takes {} inputs, the offset module needs {} channels + {} = {}",
                                                         m.offset->network.inputs(), c_off, layout::kOffsetDirectionValues,
                                                         c_off + layout::kOffsetDirectionValues));
        if (m.offset->network.outputs() != layout::kOffsetOutputs)
            fail("offset.network", fmt::format("gives {} outputs, the ray depth is 1", m.offset->network.outputs()));
        if (!(m.offset->minCos > 0.0f && m.offset->minCos <= 1.0f)) fail("offset.min_cos", "must be in (0, 1]");
    }
    auto finiteNetwork = [&](const Mlp& mlp, const std::string& name) {
        for (size_t k = 0; k < mlp.layers.size(); ++k) {
            for (float w : mlp.layers[k].weight)
                if (!std::isfinite(w)) fail(fmt::format("{}[{}].weight", name, k), "contains NaN or infinity");
            for (float b : mlp.layers[k].bias)
                if (!std::isfinite(b)) fail(fmt::format("{}[{}].bias", name, k), "contains NaN or infinity");
        }
    };
    finiteNetwork(m.decoder, "decoder.network");
    if (m.offset) finiteNetwork(m.offset->network, "offset.network");
}

Material loadMaterial(const fs::path& folder) {
    if (!fs::is_directory(folder)) throw MaterialError(folder.string() + ": material folder not found");
    const fs::path file = folder / "material.json";
    std::ifstream stream(file);
    if (!stream) throw MaterialError(file.string() + ": file not found");
    json j;
    try {
        j = json::parse(stream);
    } catch (const json::parse_error& e) {
        throw MaterialError(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
    }
    const Fields f{file.string()};
    if (f.string(j, "", "format") != "neumip-material") f.fail("format", "must be \"neumip-material\"");
    const int version = f.integer(j, "", "version");
    if (version < 1 || version > kMaterialVersion)
        f.fail("version", fmt::format("{} is not supported (1..{})", version, kMaterialVersion));
    f.onlyKeys(j, "", {"format", "version", "name", "description", "base_radius", "pyramid", "offset", "decoder", "training"});
    f.onlyKeys(f.get(j, "", "pyramid"), "pyramid", {"file", "resolution", "levels", "channels"});

    Material m;
    m.folder = folder;
    m.name = f.string(j, "", "name");
    if (j.contains("description")) m.description = f.string(j, "", "description");
    m.baseRadius = f.number(j, "", "base_radius");
    m.pyramid = readPyramid(folder, f.get(j, "", "pyramid"), "pyramid", f);

    const json& offset = f.get(j, "", "offset");
    if (!offset.is_null()) {
        f.onlyKeys(offset, "offset", {"file", "resolution", "levels", "channels", "min_cos", "network"});
        OffsetModule o;
        o.texture = readPyramid(folder, offset, "offset", f);
        o.minCos = f.number(offset, "offset", "min_cos");
        o.network = f.network(f.get(offset, "offset", "network"), "offset.network");
        m.offset = std::move(o);
    }
    const json& decoder = f.get(j, "", "decoder");
    m.decoder = f.network(f.get(decoder, "decoder", "network"), "decoder.network");
    const std::string head = f.string(decoder, "decoder", "head");
    if (!layout::parseHead(head, m.head))
        f.fail("decoder.head", fmt::format("unknown head \"{}\" (known: yuv_exp_shadow, rgb)", head));
    if (version == 1) {
        f.onlyKeys(decoder, "decoder", {"network", "head"});
    } else {
        // Version 2 declares the decoder's direction inputs and whether the cosine is factored out.
        f.onlyKeys(decoder, "decoder", {"network", "head", "inputs", "cosine_factored"});
        const json& inputs = f.get(decoder, "decoder", "inputs");
        if (!inputs.is_array()) f.fail("decoder.inputs", "must be a list of direction names (wi, wo, half)");
        m.decoderLayout.directions.clear();
        for (size_t k = 0; k < inputs.size(); ++k) {
            DirectionInput d;
            if (!inputs[k].is_string() || !layout::parseDirectionInput(inputs[k].get<std::string>(), d))
                f.fail(fmt::format("decoder.inputs[{}]", k), "must be \"wi\", \"wo\" or \"half\"");
            m.decoderLayout.directions.push_back(d);
        }
        const json& factored = f.get(decoder, "decoder", "cosine_factored");
        if (!factored.is_boolean()) f.fail("decoder.cosine_factored", "must be true or false");
        m.decoderLayout.cosineFactored = factored.get<bool>();
    }
    if (j.contains("training")) m.training = j["training"];
    validateMaterial(m, file.string());
    return m;
}

LatentPyramid buildMipChain(const Texture& level0, int levels) {
    LatentPyramid p;
    p.resolution = level0.size;
    p.channels = level0.channels;
    p.levels.push_back(level0);
    while (p.levelCount() < levels) p.levels.push_back(boxDownsample(p.levels.back()));
    return p;
}

void saveMaterial(const Material& m, const fs::path& folder, bool half) {
    validateMaterial(m, folder.string());
    fs::create_directories(folder);
    json j = {{"format", "neumip-material"}, {"version", kMaterialVersion}, {"name", m.name}};
    if (!m.description.empty()) j["description"] = m.description;
    j["base_radius"] = m.baseRadius;
    j["pyramid"] = {{"file", "pyramid.exr"}, {"resolution", m.pyramid.resolution}, {"levels", m.pyramid.levelCount()},
                    {"channels", m.pyramid.channels}};
    writeMipmappedExr(folder / "pyramid.exr", m.pyramid.levels, "L", half);
    if (m.offset) {
        j["offset"] = {{"file", "offset.exr"},
                       {"resolution", m.offset->texture.resolution},
                       {"levels", m.offset->texture.levelCount()},
                       {"channels", m.offset->texture.channels},
                       {"min_cos", m.offset->minCos},
                       {"network", networkJson(m.offset->network)}};
        writeMipmappedExr(folder / "offset.exr", m.offset->texture.levels, "O", half);
    } else {
        j["offset"] = nullptr;
        fs::remove(folder / "offset.exr");
    }
    json inputs = json::array();
    for (DirectionInput d : m.decoderLayout.directions) inputs.push_back(layout::directionInputName(d));
    j["decoder"] = {{"network", networkJson(m.decoder)},
                    {"head", layout::headName(m.head)},
                    {"inputs", inputs},
                    {"cosine_factored", m.decoderLayout.cosineFactored}};
    if (!m.training.is_null()) j["training"] = m.training;
    std::ofstream(folder / "material.json") << j.dump(1) << "\n";
}

}  // namespace neumip
