#include "train/dataset.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "imaging/periodic_blur.h"

namespace neumip::train {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
    throw DatasetError(fmt::format("{}: {}", file.string(), what));
}

const json& field(const json& object, const char* key, const std::filesystem::path& file, const std::string& where) {
    if (!object.is_object() || !object.contains(key)) fail(file, fmt::format("missing \"{}\"{}", key, where));
    return object.at(key);
}

glm::vec3 direction(const json& value, const std::filesystem::path& file, const std::string& where) {
    if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
        !value[2].is_number())
        fail(file, where + " is not an array of 3 numbers");
    const glm::vec3 w(value[0].get<float>(), value[1].get<float>(), value[2].get<float>());
    // Directions are written as unit vectors; 1e-3 allows for printing them with few digits.
    if (!std::isfinite(w.x + w.y + w.z) || std::abs(glm::length(w) - 1.0f) > 1e-3f)
        fail(file, where + " is not a unit vector");
    if (w.z <= 0.0f) fail(file, where + " points below the surface (z <= 0)");
    return w;
}

bool isPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

// Reads one level's query file and checks every sample (docs/dataset-format.md).
std::vector<float> readQueries(const QueryFile& q, int buffers) {
    const std::string name = q.file.string();
    Image image;
    try {
        image = readImage(q.file);
    } catch (const std::exception& e) {
        throw DatasetError(fmt::format("{}: cannot read the query file ({})", name, e.what()));
    }
    if (image.channels != kQueryValues)
        throw DatasetError(fmt::format("{}: has {} channels, a query file has {} (u v wi wo RGB)", name, image.channels,
                                       kQueryValues));
    for (int c = 0; c < kQueryValues; ++c)
        if (image.channelNames.size() != size_t(kQueryValues) || image.channelNames[c] != kQueryChannelNames[c])
            throw DatasetError(fmt::format("{}: channel {} is named \"{}\", a query file's channel {} is \"{}\"", name, c,
                                           c < int(image.channelNames.size()) ? image.channelNames[c] : "",
                                           c, kQueryChannelNames[c]));
    if (image.width != q.resolution || image.height != q.resolution * buffers)
        throw DatasetError(fmt::format("{}: is {}x{}, level {} with {} buffers needs {}x{}", name, image.width, image.height,
                                       q.level, buffers, q.resolution, q.resolution * buffers));
    const int64_t n = int64_t(image.width) * image.height;
    for (int64_t k = 0; k < n; ++k) {
        const float* v = &image.pixels[size_t(k) * kQueryValues];
        const int64_t x = k % image.width, y = k / image.width;
        for (int c = 0; c < kQueryValues; ++c)
            if (!std::isfinite(v[c]))
                throw DatasetError(fmt::format("{}: pixel ({}, {}) channel {} is NaN or Inf", name, x, y, c));
        for (int w = 0; w < 2; ++w) {
            const glm::vec3 d(v[2 + 3 * w], v[3 + 3 * w], v[4 + 3 * w]);
            const char* which = w == 0 ? "wi" : "wo";
            if (d.z <= 0.0f)
                throw DatasetError(fmt::format("{}: pixel ({}, {}) {} points below the surface (z <= 0)", name, x, y, which));
            if (std::abs(glm::length(d) - 1.0f) > 1e-3f)
                throw DatasetError(fmt::format("{}: pixel ({}, {}) {} is not a unit vector", name, x, y, which));
        }
    }
    return std::move(image.pixels);
}

}  // namespace

Dataset readDataset(const std::filesystem::path& folder) {
    const std::filesystem::path file = folder / "dataset.json";
    std::ifstream in(file);
    if (!in) fail(file, "cannot open (is this a dataset folder written by `neumip-reference dataset`?)");
    json doc;
    try {
        in >> doc;
    } catch (const json::exception& e) {
        fail(file, fmt::format("not valid JSON: {}", e.what()));
    }
    if (!doc.is_object()) fail(file, "not a JSON object");
    try {
        if (field(doc, "format", file, "") != "neumip-dataset") fail(file, "\"format\" is not \"neumip-dataset\"");
        const json& version = field(doc, "version", file, "");
        if (version != 1 && version != 2) fail(file, "unsupported \"version\" (expected 1 or 2)");
        Dataset dataset;
        const std::string kind = version == 2 ? field(doc, "kind", file, "").get<std::string>() : "images";
        if (kind == "queries") dataset.kind = DatasetKind::Queries;
        else if (kind != "images") fail(file, "\"kind\" must be \"images\" or \"queries\"");
        dataset.folder = std::filesystem::absolute(folder);
        dataset.name = doc.value("name", folder.filename().string());
        dataset.source = doc.value("source", "");
        const json& resolution = field(doc, "resolution", file, "");
        if (!resolution.is_number_integer() || !isPowerOfTwo(resolution.get<int>()) || resolution.get<int>() < 2)
            fail(file, "\"resolution\" must be a power of two >= 2");
        dataset.resolution = resolution.get<int>();
        const json& radius = field(doc, "base_radius", file, "");
        if (!radius.is_number() || !(radius.get<double>() > 0.0) || !std::isfinite(radius.get<double>()))
            fail(file, "\"base_radius\" must be a positive number");
        dataset.baseRadius = radius.get<float>();
        const json& pairs = field(doc, "pairs", file, "");
        if (!pairs.is_array()) fail(file, "\"pairs\" is not an array");
        if (pairs.empty()) fail(file, "\"pairs\" is empty: the dataset has no images");
        for (size_t k = 0; k < pairs.size(); ++k) {
            const std::string where = fmt::format(" in pairs[{}]", k);
            const json& p = pairs[k];
            DirectionPair pair;
            const json& image = field(p, "image", file, where);
            if (!image.is_string()) fail(file, "\"image\"" + where + " is not a string");
            pair.image = dataset.folder / image.get<std::string>();
            pair.wi = direction(field(p, "wi", file, where), file, "\"wi\"" + where);
            pair.wo = direction(field(p, "wo", file, where), file, "\"wo\"" + where);
            const json& split = field(p, "split", file, where);
            if (split == "validation")
                pair.validation = true;
            else if (split != "train")
                fail(file, "\"split\"" + where + " must be \"train\" or \"validation\"");
            dataset.pairs.push_back(pair);
        }
        const auto validationCount =
            std::count_if(dataset.pairs.begin(), dataset.pairs.end(), [](const DirectionPair& p) { return p.validation; });
        if (validationCount == 0) fail(file, "no pair has \"split\": \"validation\" (held-out pairs are required)");
        if (dataset.kind == DatasetKind::Images) {
            if (validationCount == ptrdiff_t(dataset.pairs.size())) fail(file, "no pair has \"split\": \"train\"");
            return dataset;
        }
        if (validationCount != ptrdiff_t(dataset.pairs.size()))
            fail(file, "a query dataset's \"pairs\" are held-out pairs: every \"split\" must be \"validation\"");
        const json& buffers = field(doc, "buffers", file, "");
        if (!buffers.is_number_integer() || buffers.get<int>() < 1) fail(file, "\"buffers\" must be a positive integer");
        dataset.buffers = buffers.get<int>();
        const json& levels = field(doc, "levels", file, "");
        if (!levels.is_number_integer() || levels.get<int>() < 1 || (dataset.resolution >> (levels.get<int>() - 1)) < 1)
            fail(file, fmt::format("\"levels\" must be 1 .. {} for resolution {}", int(std::log2(dataset.resolution)) + 1,
                                   dataset.resolution));
        const json& queries = field(doc, "queries", file, "");
        if (!queries.is_array() || int(queries.size()) != levels.get<int>())
            fail(file, "\"queries\" must list one file per level");
        for (size_t s = 0; s < queries.size(); ++s) {
            const std::string where = fmt::format(" in queries[{}]", s);
            QueryFile q;
            const json& name = field(queries[s], "file", file, where);
            if (!name.is_string()) fail(file, "\"file\"" + where + " is not a string");
            q.file = dataset.folder / name.get<std::string>();
            const json& level = field(queries[s], "level", file, where);
            if (level != int(s)) fail(file, fmt::format("\"level\"{} must be {}", where, s));
            q.level = int(s);
            const json& n = field(queries[s], "resolution", file, where);
            if (n != (dataset.resolution >> s))
                fail(file, fmt::format("\"resolution\"{} must be {} (resolution >> level)", where, dataset.resolution >> s));
            q.resolution = dataset.resolution >> s;
            dataset.queries.push_back(q);
        }
        return dataset;
    } catch (const json::exception& e) {
        fail(file, fmt::format("unexpected value: {}", e.what()));
    }
}

DatasetTargets buildTargets(const Dataset& dataset, int levels, int threads, const PeriodicBlur& blurIn) {
    const PeriodicBlur blur = blurIn ? blurIn : PeriodicBlur(periodicGaussianBlur);
    const int R = dataset.resolution;
    if ((R >> (levels - 1)) < 1)
        throw DatasetError(fmt::format("{}: {} levels need a resolution of at least {} (dataset: {})",
                                       (dataset.folder / "dataset.json").string(), levels, 1 << (levels - 1), R));
    DatasetTargets targets;
    std::vector<std::pair<LevelTargets*, int>> slot(dataset.pairs.size());  // where each pair goes
    for (LevelTargets* split : {&targets.train, &targets.validation}) {
        split->resolution = R;
        split->levels = levels;
    }
    for (size_t k = 0; k < dataset.pairs.size(); ++k) {
        LevelTargets& split = dataset.pairs[k].validation ? targets.validation : targets.train;
        slot[k] = {&split, split.pairCount()};
        split.wi.push_back(dataset.pairs[k].wi);
        split.wo.push_back(dataset.pairs[k].wo);
    }
    for (LevelTargets* split : {&targets.train, &targets.validation})
        split->rgb.resize(size_t(split->pairCount()) * levels * R * R * 3);

    std::atomic<size_t> next{0};
    std::vector<std::string> errors(dataset.pairs.size());
    auto work = [&] {
        for (size_t k; (k = next++) < dataset.pairs.size();) {
            try {
                const Image image = readImage(dataset.pairs[k].image);
                if (image.width != R || image.height != R)
                    throw DatasetError(fmt::format("{}: image is {}x{}, the dataset's resolution is {}",
                                                   dataset.pairs[k].image.string(), image.width, image.height, R));
                if (image.channels < 3)
                    throw DatasetError(fmt::format("{}: image has {} channels, RGB needed",
                                                   dataset.pairs[k].image.string(), image.channels));
                for (float value : image.pixels)
                    if (!std::isfinite(value))
                        throw DatasetError(fmt::format("{}: image contains NaN or Inf", dataset.pairs[k].image.string()));
                auto [split, index] = slot[k];
                for (int s = 0; s < levels; ++s) {
                    const double sigma = dataset.baseRadius * std::ldexp(1.0, s);
                    const Image level = blur(image, extraBlurSigma(sigma, dataset.baseRadius));
                    for (int r = 0; r < R; ++r)
                        for (int i = 0; i < R; ++i) {
                            float* out = const_cast<float*>(split->at(index, s, r, i));
                            for (int c = 0; c < 3; ++c) out[c] = level.at(i, r, c);
                        }
                }
            } catch (const std::exception& e) {
                errors[k] = e.what();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (const std::string& e : errors)
        if (!e.empty()) throw DatasetError(e);
    if (dataset.kind == DatasetKind::Queries) {
        if (int(dataset.queries.size()) < levels)
            throw DatasetError(fmt::format("{}: has query files for {} levels, {} were asked for",
                                           (dataset.folder / "dataset.json").string(), dataset.queries.size(), levels));
        for (int s = 0; s < levels; ++s) targets.queries.perLevel.push_back(readQueries(dataset.queries[s], dataset.buffers));
    }
    return targets;
}

}  // namespace neumip::train
