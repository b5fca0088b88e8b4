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
        if (field(doc, "version", file, "") != 1) fail(file, "unsupported \"version\" (expected 1)");
        Dataset dataset;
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
        if (validationCount == ptrdiff_t(dataset.pairs.size())) fail(file, "no pair has \"split\": \"train\"");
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
    return targets;
}

}  // namespace neumip::train
