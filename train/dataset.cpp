#include "train/dataset.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "imaging/periodic_blur.h"
#include "json/field_reader.h"

namespace neumip::train {
namespace {

using nlohmann::json;

glm::vec3 direction(const JsonField& value) {
    if (!value.value().is_array() || value.size() != 3) value.fail("must be an array of 3 numbers");
    const glm::vec3 w(float(value[size_t(0)].number()), float(value[size_t(1)].number()), float(value[size_t(2)].number()));
    // Directions are written as unit vectors; 1e-3 allows for printing them with few digits.
    if (!std::isfinite(w.x + w.y + w.z) || std::abs(glm::length(w) - 1.0f) > 1e-3f) value.fail("is not a unit vector");
    if (w.z <= 0.0f) value.fail("points below the surface (z <= 0)");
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
    const json doc = readJsonFile(file, raiseError<DatasetError>,
                                  " (is this a dataset folder written by `neumip-reference dataset`?)");
    const JsonField root(file.string(), raiseError<DatasetError>, doc);
    if (root.object()["format"].value() != "neumip-dataset") root.child("format").fail("must be \"neumip-dataset\"");
    const int version = root["version"].integer();
    if (version < 1 || version > 3) root.child("version").fail(fmt::format("{} is not supported (1, 2 or 3)", version));
    Dataset dataset;
    const std::string kind = version >= 2 ? root["kind"].string() : "images";
    if (kind == "queries") dataset.kind = DatasetKind::Queries;
    else if (kind != "images") root.child("kind").fail("must be \"images\" or \"queries\"");
    // The keys reference/dataset.cpp writes (a query dataset adds its levels and files).
    if (dataset.kind == DatasetKind::Images)
        root.onlyKeys({"format", "version", "kind", "source", "name", "resolution", "base_radius", "spp", "bounces", "seed",
                       "sampler", "directions", "max_disk_radius", "height_scale", "pairs"});
    else
        root.onlyKeys({"format", "version", "kind", "source", "name", "resolution", "base_radius", "spp", "bounces", "seed",
                       "sampler", "directions", "max_disk_radius", "mirror_fraction", "mirror_roughness", "mirror_buffers", "grazing_fraction", "grazing_buffers",
                       "height_scale", "pairs",
                       "levels", "buffers", "queries", "held_out_buffers", "held_out_queries"});
    if (version < 3)
        for (const char* key : {"held_out_buffers", "held_out_queries"})
            if (root.has(key)) root.child(key).fail("needs version 3 (held-out query buffers)");
    dataset.folder = std::filesystem::absolute(folder);
    dataset.name = root.has("name") ? root["name"].string() : folder.filename().string();
    dataset.source = root.has("source") ? root["source"].string() : "";
    const JsonField resolution = root["resolution"];
    if (!resolution.value().is_number_integer() || !isPowerOfTwo(resolution.integer()) || resolution.integer() < 2)
        resolution.fail("must be a power of two >= 2");
    dataset.resolution = resolution.integer();
    const JsonField radius = root["base_radius"];
    if (!radius.value().is_number() || !(radius.number() > 0.0)) radius.fail("must be a positive number");
    dataset.baseRadius = float(radius.number());
    const JsonField pairs = root["pairs"];
    if (pairs.size() == 0) pairs.fail("is empty: the dataset has no images");
    for (size_t k = 0; k < pairs.size(); ++k) {
        const JsonField p = pairs[k];
        p.onlyKeys({"image", "wi", "wo", "split"});
        DirectionPair pair;
        pair.image = dataset.folder / p["image"].string();
        pair.wi = direction(p["wi"]);
        pair.wo = direction(p["wo"]);
        const JsonField split = p["split"];
        if (split.value() == "validation") pair.validation = true;
        else if (split.value() != "train") split.fail("must be \"train\" or \"validation\"");
        dataset.pairs.push_back(pair);
    }
    const auto validationCount =
        std::count_if(dataset.pairs.begin(), dataset.pairs.end(), [](const DirectionPair& p) { return p.validation; });
    if (validationCount == 0) pairs.fail("no pair has \"split\": \"validation\" (held-out pairs are required)");
    if (dataset.kind == DatasetKind::Images) {
        if (validationCount == ptrdiff_t(dataset.pairs.size())) pairs.fail("no pair has \"split\": \"train\"");
        return dataset;
    }
    if (validationCount != ptrdiff_t(dataset.pairs.size()))
        pairs.fail("a query dataset's pairs are held-out pairs: every \"split\" must be \"validation\"");
    const JsonField buffers = root["buffers"];
    if (!buffers.value().is_number_integer() || buffers.integer() < 1) buffers.fail("must be a positive integer");
    dataset.buffers = buffers.integer();
    // The trailing buffers not drawn like the held-out pairs (docs/dataset-format.md).
    int biased = 0;
    for (const char* key : {"grazing_buffers", "mirror_buffers"}) {
        if (!root.has(key)) continue;
        const JsonField field = root[key];
        if (!field.value().is_number_integer() || field.integer() < 0 || biased + field.integer() >= dataset.buffers)
            field.fail(fmt::format("must be an integer 0 .. {} (buffers - 1 - the other non-uniform buffers)",
                                   dataset.buffers - 1 - biased));
        biased += field.integer();
    }
    dataset.nonUniformBuffers = biased;
    const JsonField levels = root["levels"];
    if (!levels.value().is_number_integer() || levels.integer() < 1 || (dataset.resolution >> (levels.integer() - 1)) < 1)
        levels.fail(fmt::format("must be 1 .. {} for resolution {}", int(std::log2(dataset.resolution)) + 1, dataset.resolution));
    auto readFiles = [&](const char* key) {
        const JsonField files = root[key];
        if (int(files.size()) != levels.integer()) files.fail("must list one file per level");
        std::vector<QueryFile> out;
        for (size_t s = 0; s < files.size(); ++s) {
            const JsonField entry = files[s];
            entry.onlyKeys({"file", "level", "resolution"});
            QueryFile q;
            q.file = dataset.folder / entry["file"].string();
            if (entry["level"].value() != int(s)) entry.child("level").fail(fmt::format("must be {}", s));
            q.level = int(s);
            if (entry["resolution"].value() != (dataset.resolution >> s))
                entry.child("resolution").fail(fmt::format("must be {} (resolution >> level)", dataset.resolution >> s));
            q.resolution = dataset.resolution >> s;
            out.push_back(q);
        }
        return out;
    };
    dataset.queries = readFiles("queries");
    if (root.has("held_out_buffers") || root.has("held_out_queries")) {
        const JsonField heldOut = root["held_out_buffers"];
        if (!heldOut.value().is_number_integer() || heldOut.integer() < 1) heldOut.fail("must be a positive integer");
        dataset.heldOutBuffers = heldOut.integer();
        dataset.heldOutQueries = readFiles("held_out_queries");
    }
    return dataset;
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
        targets.queries.buffers = dataset.buffers;
        targets.queries.uniformBuffers = dataset.buffers - dataset.nonUniformBuffers;
        if (dataset.heldOutBuffers > 0) {
            for (int s = 0; s < levels; ++s)
                targets.heldOutQueries.perLevel.push_back(readQueries(dataset.heldOutQueries[s], dataset.heldOutBuffers));
            targets.heldOutQueries.buffers = targets.heldOutQueries.uniformBuffers = dataset.heldOutBuffers;
        }
    }
    return targets;
}

}  // namespace neumip::train
