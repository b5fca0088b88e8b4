#include "material/material.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "json/field_reader.h"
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

Mlp readNetwork(const JsonField& v) {
    if (v.size() == 0) v.fail("must be a non-empty list of layers");
    Mlp mlp;
    for (size_t k = 0; k < v.size(); ++k) {
        const JsonField l = v[k];
        l.onlyKeys({"weight", "bias"});
        const JsonField w = l["weight"];
        if (w.size() == 0) w.fail("must be a non-empty list of rows");
        DenseLayer layer;
        layer.outputs = int(w.size());
        for (size_t o = 0; o < w.size(); ++o) {
            std::vector<float> row = w[o].numbers();
            if (o == 0) layer.inputs = int(row.size());
            if (int(row.size()) != layer.inputs || row.empty())
                w[o].fail(fmt::format("has {} columns, row 0 has {}", row.size(), layer.inputs));
            layer.weight.insert(layer.weight.end(), row.begin(), row.end());
        }
        layer.bias = l["bias"].numbers();
        if (int(layer.bias.size()) != layer.outputs)
            l.child("bias").fail(fmt::format("has {} values, the weight has {} rows", layer.bias.size(), layer.outputs));
        if (!mlp.layers.empty() && mlp.layers.back().outputs != layer.inputs)
            w.fail(fmt::format("takes {} inputs, the previous layer gives {}", layer.inputs, mlp.layers.back().outputs));
        mlp.layers.push_back(std::move(layer));
    }
    return mlp;
}

bool isPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

// Reads a latent texture file and checks it against its JSON description.
LatentPyramid readPyramid(const fs::path& folder, const JsonField& desc) {
    const std::string& key = desc.path();
    const fs::path file = folder / desc["file"].string();
    LatentPyramid p;
    p.resolution = desc["resolution"].integer();
    const int levels = desc["levels"].integer();
    p.channels = desc["channels"].integer();
    if (!isPowerOfTwo(p.resolution)) desc.child("resolution").fail(fmt::format("{} is not a power of two", p.resolution));
    if (levels < 1 || (p.resolution >> (levels - 1)) < 1)
        desc.child("levels").fail(fmt::format("{} levels do not fit resolution {}", levels, p.resolution));
    if (p.channels < 1 || p.channels > layout::kMaxLatentChannels)
        desc.child("channels").fail(fmt::format("{} is not in 1..{}", p.channels, layout::kMaxLatentChannels));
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
    // Checked before the input count, which depends on the number of reads.
    if (const auto& light = m.decoderLayout.lightRead) {
        if (!m.offset) fail("decoder.light_read", "needs the offset module (it follows the offset network's depth)");
        if (light->scales.empty() || int(light->scales.size()) > layout::kMaxLightReads)
            fail("decoder.light_read.scales", fmt::format("must hold 1..{} scales", layout::kMaxLightReads));
        for (float scale : light->scales)
            if (!(std::isfinite(scale) && scale != 0.0f)) fail("decoder.light_read.scales", "each must be a finite non-zero number");
        if (!(light->minCos > 0.0f && light->minCos <= 1.0f)) fail("decoder.light_read.min_cos", "must be in (0, 1]");
    }
    if (m.decoder.inputs() != m.decoderLayout.inputs(c))
        fail("decoder.network[0].weight",
             fmt::format("takes {} inputs, the decoder needs {} direction values + {} x {} channels = {}", m.decoder.inputs(),
                         directions, m.decoderLayout.latentReads(), c, m.decoderLayout.inputs(c)));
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
        if (m.offset->steps < 1 || m.offset->steps > kMaxOffsetSteps)
            fail("offset.steps", fmt::format("must be in 1..{}", kMaxOffsetSteps));
        if (const auto& march = m.offset->march) {
            if (march->samples < 1 || march->samples > kMaxMarchSamples)
                fail("offset.march.samples", fmt::format("must be in 1..{}", kMaxMarchSamples));
            if (!(march->depth > 0.0f && march->depth <= 1.0f)) fail("offset.march.depth", "must be in (0, 1]");
            if (m.offset->steps != 1) fail("offset.march", "needs offset.steps = 1 (the march replaces the fixed-point steps)");
        }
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
    const json j = readJsonFile(file, raiseError<MaterialError>);
    const JsonField root(file.string(), raiseError<MaterialError>, j);
    if (root["format"].string() != "neumip-material") root.child("format").fail("must be \"neumip-material\"");
    const int version = root["version"].integer();
    if (version < 1 || version > kMaterialVersion)
        root.child("version").fail(fmt::format("{} is not supported (1..{})", version, kMaterialVersion));
    root.onlyKeys({"format", "version", "name", "description", "base_radius", "pyramid", "offset", "decoder", "training"});
    root["pyramid"].onlyKeys({"file", "resolution", "levels", "channels"});

    Material m;
    m.folder = folder;
    m.name = root["name"].string();
    if (auto d = root.find("description")) m.description = d->string();
    m.baseRadius = float(root["base_radius"].number());
    m.pyramid = readPyramid(folder, root["pyramid"]);

    const JsonField offset = root["offset"];
    if (!offset.isNull()) {
        if (version < 3) offset.onlyKeys({"file", "resolution", "levels", "channels", "min_cos", "network"});
        else if (version < 6) offset.onlyKeys({"file", "resolution", "levels", "channels", "min_cos", "network", "steps"});
        else offset.onlyKeys({"file", "resolution", "levels", "channels", "min_cos", "network", "steps", "march"});
        OffsetModule o;
        o.texture = readPyramid(folder, offset);
        o.minCos = float(offset["min_cos"].number());
        if (version >= 3) o.steps = offset["steps"].integer();
        if (auto march = offset.find("march"); march && !march->isNull()) {  // onlyKeys refused it before version 6
            march->onlyKeys({"samples", "depth"});
            o.march = OffsetModule::March{(*march)["samples"].integer(), float((*march)["depth"].number())};
        }
        o.network = readNetwork(offset["network"]);
        m.offset = std::move(o);
    }
    const JsonField decoder = root["decoder"];
    m.decoder = readNetwork(decoder["network"]);
    const std::string head = decoder["head"].string();
    if (!layout::parseHead(head, m.head))
        decoder.child("head").fail(fmt::format("unknown head \"{}\" (known: yuv_exp_shadow, rgb)", head));
    if (version == 1) {
        decoder.onlyKeys({"network", "head"});
    } else {
        // Version 2 declares the decoder's direction inputs and whether the cosine is factored out.
        // Version 4 may add the light read.
        if (version < 4) decoder.onlyKeys({"network", "head", "inputs", "cosine_factored"});
        else decoder.onlyKeys({"network", "head", "inputs", "cosine_factored", "light_read"});
        const JsonField inputs = decoder["inputs"];
        if (!inputs.value().is_array()) inputs.fail("must be a list of direction names (wi, wo, half)");
        m.decoderLayout.directions.clear();
        for (size_t k = 0; k < inputs.size(); ++k) {
            DirectionInput d;
            if (!inputs[k].value().is_string() || !layout::parseDirectionInput(inputs[k].string(), d))
                inputs[k].fail("must be \"wi\", \"wo\" or \"half\"");
            m.decoderLayout.directions.push_back(d);
        }
        m.decoderLayout.cosineFactored = decoder["cosine_factored"].boolean();
        // Present only in version 4 and later: onlyKeys above refuses it in older files. Version 4
        // holds one scale, version 5 a list.
        if (auto light = decoder.find("light_read"); light && !light->isNull()) {
            LightRead read;
            read.scales.clear();
            if (version == 4) {
                light->onlyKeys({"scale", "min_cos"});
                read.scales.push_back(float((*light)["scale"].number()));
            } else {
                light->onlyKeys({"scales", "min_cos"});
                read.scales = (*light)["scales"].numbers();
            }
            read.minCos = float((*light)["min_cos"].number());
            m.decoderLayout.lightRead = read;
        }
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
                       {"steps", m.offset->steps},
                       {"network", networkJson(m.offset->network)}};
        if (const auto& march = m.offset->march)
            j["offset"]["march"] = {{"samples", march->samples}, {"depth", march->depth}};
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
    if (const auto& light = m.decoderLayout.lightRead)
        j["decoder"]["light_read"] = {{"scales", light->scales}, {"min_cos", light->minCos}};
    if (!m.training.is_null()) j["training"] = m.training;
    std::ofstream(folder / "material.json") << j.dump(1) << "\n";
}

}  // namespace neumip
