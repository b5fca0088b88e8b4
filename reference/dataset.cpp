#include "reference/dataset.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "imaging/query_file.h"
#include "reference/footprint_image.h"
#include "reference/progress.h"
#include "reference/random.h"

namespace neumip::reference {
namespace {

// Stream ids: the training and validation directions, the images' samples and the queries
// never share a generator, so adding validation pairs does not change the training pairs.
constexpr uint64_t kTrainDirections = 1, kValidationDirections = 2, kImageSamples = 3, kQueryDirections = 5,
                   kQuerySamples = 6;

nlohmann::json commonIndex(const DatasetOptions& o, const MaterialSource& source) {
    nlohmann::json index;
    index["format"] = "neumip-dataset";
    // Version 3: the queries kind's held-out buffers (read from version 3 on).
    index["version"] = o.kind == DatasetKind::Queries ? 3 : 1;
    if (o.kind == DatasetKind::Queries) index["kind"] = "queries";
    index["source"] = o.source.generic_string();
    index["name"] = source.name;
    index["resolution"] = o.resolution;
    index["base_radius"] = o.baseRadius;
    index["spp"] = o.spp;
    index["bounces"] = o.bounces;
    index["seed"] = o.seed;
    index["sampler"] = samplerName(o.sampler);
    const QueryDirections& d = o.queryDirections;
    const bool queries = o.kind == DatasetKind::Queries;
    const bool mirrored = queries && d.mirrorBuffers(o.buffers) > 0, grazing = queries && d.grazingBuffers(o.buffers) > 0;
    index["directions"] = mirrored && grazing ? "mirror-grazing-mixture"
                          : mirrored          ? "mirror-mixture"
                          : grazing           ? "grazing-mixture"
                                              : "uniform-projected-disk";
    index["max_disk_radius"] = o.maxDiskRadius;
    if (mirrored) {
        index["mirror_fraction"] = d.mirrorFraction;
        index["mirror_roughness"] = d.mirrorRoughness;
        index["mirror_buffers"] = d.mirrorBuffers(o.buffers);
    }
    if (grazing) {
        index["grazing_fraction"] = d.grazingFraction;
        index["grazing_buffers"] = d.grazingBuffers(o.buffers);
    }
    index["height_scale"] = source.depth;
    return index;
}

// Renders the dataset into `dir`. With `existing` (the index of a query dataset made with these
// options), only its held-out buffers, and an index that is `existing` with them added.
DatasetReport writeDataset(const DatasetOptions& o, const std::filesystem::path& dir, const nlohmann::json* existing) {
    const bool queries = o.kind == DatasetKind::Queries;
    if (queries && (o.levels < 1 || (o.resolution >> (o.levels - 1)) < 1))
        throw std::runtime_error("--levels " + std::to_string(o.levels) + ": resolution " + std::to_string(o.resolution) +
                                 " has fewer levels");
    const MaterialSource source = loadSource(o.source);
    const PeriodicScene scene(source, o.threads);
    // Queries: only the held-out pairs are images, keyed as in an image dataset of o.pairs
    // training pairs (same seed, same images).
    std::vector<DirectionPair> directions = datasetDirections(o.seed, o.pairs, o.validation, o.maxDiskRadius);
    const int firstImage = queries ? o.pairs : 0;
    std::filesystem::create_directories(dir / "images");

    nlohmann::json index = commonIndex(o, source);
    uint64_t work = existing ? 0 : uint64_t(directions.size() - firstImage) * o.resolution;
    if (queries) {
        index["levels"] = o.levels;
        index["buffers"] = o.buffers;
        index["queries"] = nlohmann::json::array();
        for (int s = 0; s < o.levels; ++s) work += uint64_t((existing ? 0 : o.buffers) + o.heldOutBuffers) * (o.resolution >> s);
    }
    index["pairs"] = nlohmann::json::array();
    if (existing) {
        // Held-out buffers fit a dataset only if it was rendered with the same settings.
        for (const auto& [key, value] : index.items()) {
            if (key == "version" || key == "queries" || key == "pairs") continue;
            if (!existing->contains(key) || (*existing)[key] != value)
                throw std::runtime_error((o.out / "dataset.json").string() + ": \"" + key + "\" is " +
                                         (existing->contains(key) ? (*existing)[key].dump() : "missing") +
                                         ", this command gives " + value.dump() +
                                         "; held-out buffers are added only to a dataset made with the same settings");
        }
        index["queries"] = (*existing)["queries"];
        index["pairs"] = (*existing)["pairs"];
    }
    Progress progress("dataset " + source.name, work, o.progress);
    auto advance = [&](uint64_t rays) { progress.advance(1, rays); };

    if (queries) {
        std::filesystem::create_directories(dir / "queries");
        if (o.queryDirections.mirrorBuffers(o.buffers) + o.queryDirections.grazingBuffers(o.buffers) >= o.buffers)
            throw std::runtime_error("--mirror-fraction and --grazing-fraction leave no uniform buffer of " +
                                     std::to_string(o.buffers) + " (the trainer measures its train / held-out gap on those)");
        // `count` buffers of level `level` into one file, buffer k drawn as stream buffer
        // firstStream + k of the given kind.
        auto renderBuffers = [&](int level, int count, int firstStream, auto kindOf, const std::string& name) {
            const int n = o.resolution >> level;
            Image image(n, count * n, kQueryChannels);
            image.channelNames.assign(kQueryChannelNames.begin(), kQueryChannelNames.end());
            forEachRow(
                count * n, o.threads,
                [&](int row, RayCounter& counter) {
                    const int k = row / n, r = row % n, stream = firstStream + k;
                    const QueryKind kind = kindOf(k);
                    const uint64_t samples = hashKey(o.seed, kQuerySamples, uint64_t(level), uint64_t(stream));
                    for (int i = 0; i < n; ++i) {
                        const Query q = datasetQuery(o.seed, level, stream, i, r, n, o.maxDiskRadius, kind,
                                                       o.queryDirections.mirrorRoughness);
                        const glm::dvec3 m = estimateFootprint(scene, source, q.u, o.baseRadius / n, q.wo,
                                                               PatchLight::directional(q.wi), o.spp, o.bounces, o.sampler,
                                                               hashKey(samples, uint64_t(i), uint64_t(r)), counter);
                        const float values[kQueryChannels] = {float(q.u.x), float(q.u.y), q.wi.x, q.wi.y, q.wi.z, q.wo.x, q.wo.y, q.wo.z,
                                                  float(m.x),   float(m.y),   float(m.z)};
                        for (int c = 0; c < kQueryChannels; ++c) image.at(i, row, c) = values[c];
                    }
                },
                advance);
            writeImage(dir / name, image);
            if (o.fileWritten) o.fileWritten(dir / name);
            return nlohmann::json{{"file", name}, {"level", level}, {"resolution", n}};
        };
        for (int level = 0; level < o.levels && !existing; ++level)
            index["queries"].push_back(renderBuffers(
                level, o.buffers, 0, [&](int k) { return o.queryDirections.kindOf(k, o.buffers); },
                "queries/level" + std::to_string(level) + ".exr"));
        if (o.heldOutBuffers > 0) {
            index["held_out_buffers"] = o.heldOutBuffers;
            index["held_out_queries"] = nlohmann::json::array();
            for (int level = 0; level < o.levels; ++level)
                index["held_out_queries"].push_back(renderBuffers(
                    level, o.heldOutBuffers, kHeldOutBufferBase, [](int) { return QueryKind::Uniform; },
                    "queries/held_out_level" + std::to_string(level) + ".exr"));
        }
    }

    for (size_t k = size_t(firstImage); k < directions.size() && !existing; ++k) {
        const DirectionPair& p = directions[k];
        FootprintSettings s;
        s.resolution = o.resolution;
        s.sigma = o.baseRadius;
        s.spp = o.spp;
        s.bounces = o.bounces;
        s.threads = o.threads;
        s.sampler = o.sampler;
        s.key = hashKey(o.seed, kImageSamples, k);
        const Image image = renderFootprintImage(scene, source, p.wi, p.wo, s, advance);
        char name[32];
        std::snprintf(name, sizeof name, "images/%04zu.exr", k - firstImage);
        writeImage(dir / name, image);
        if (o.fileWritten) o.fileWritten(dir / name);
        index["pairs"].push_back({{"image", name},
                                  {"wi", {p.wi.x, p.wi.y, p.wi.z}},
                                  {"wo", {p.wo.x, p.wo.y, p.wo.z}},
                                  {"split", p.validation ? "validation" : "train"}});
    }
    progress.finish();
    std::ofstream out(dir / "dataset.json");
    out << index.dump(2) << "\n";
    if (!out) throw std::runtime_error((dir / "dataset.json").string() + ": cannot write");
    return {progress.seconds(), progress.rays()};
}

// The held-out buffers of an existing query dataset: rendered beside it in `target`.held_out.partial,
// then moved in, dataset.json last, so a failed run leaves the dataset as it was.
DatasetReport addHeldOutBuffers(const DatasetOptions& o, const std::filesystem::path& target) {
    namespace fs = std::filesystem;
    const fs::path file = target / "dataset.json";
    if (o.kind != DatasetKind::Queries || o.heldOutBuffers < 1)
        throw std::runtime_error("--add-held-out: needs --kind queries and --held-out-buffers >= 1");
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file.string() + ": cannot read (--add-held-out adds to an existing query dataset)");
    nlohmann::json existing;
    try {
        in >> existing;
    } catch (const std::exception& e) {
        throw std::runtime_error(file.string() + ": not valid JSON (" + e.what() + ")");
    }
    if (existing.contains("held_out_buffers"))
        throw std::runtime_error(file.string() + ": \"held_out_buffers\" is already there (" +
                                 existing["held_out_buffers"].dump() + ")");
    const fs::path partial = target.string() + ".held_out.partial";
    fs::remove_all(partial);
    DatasetReport report;
    try {
        report = writeDataset(o, partial, &existing);
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(partial, ignored);
        throw;
    }
    for (int level = 0; level < o.levels; ++level) {
        const std::string name = "queries/held_out_level" + std::to_string(level) + ".exr";
        fs::rename(partial / name, target / name);
    }
    fs::rename(partial / "dataset.json", file);
    fs::remove_all(partial);
    return report;
}

}  // namespace

glm::vec3 sampleProjectedDisk(double xi0, double xi1, double radius) {
    const double r = radius * std::sqrt(xi0), phi = 2.0 * M_PI * xi1;
    const double x = r * std::cos(phi), y = r * std::sin(phi);
    return glm::vec3(float(x), float(y), float(std::sqrt(std::max(0.0, 1.0 - x * x - y * y))));
}

std::vector<DirectionPair> datasetDirections(uint64_t seed, int pairs, int validation, double radius) {
    std::vector<DirectionPair> out;
    for (int split = 0; split < 2; ++split) {
        Random random(hashKey(seed, split == 0 ? kTrainDirections : kValidationDirections));
        const int count = split == 0 ? pairs : validation;
        for (int k = 0; k < count; ++k) {
            DirectionPair p;
            const double a = random.uniformDouble(), b = random.uniformDouble();
            const double c = random.uniformDouble(), d = random.uniformDouble();
            p.wi = sampleProjectedDisk(a, b, radius);
            p.wo = sampleProjectedDisk(c, d, radius);
            p.validation = split == 1;
            out.push_back(p);
        }
    }
    return out;
}

glm::vec3 reflectAboutGgxHalfVector(glm::vec3 wi, double alpha, double xi0, double xi1) {
    const double tanTheta = alpha * std::sqrt(xi0 / std::max(1.0 - xi0, 1e-12)), phi = 2.0 * M_PI * xi1;
    const double cosTheta = 1.0 / std::sqrt(1.0 + tanTheta * tanTheta), sinTheta = tanTheta * cosTheta;
    const glm::dvec3 h(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
    const glm::dvec3 w(wi);
    return glm::vec3(glm::normalize(2.0 * glm::dot(w, h) * h - w));
}

glm::vec3 sampleCap(double xi0, double xi1, double radius) {
    const double zMin = std::sqrt(std::max(0.0, 1.0 - radius * radius));
    const double z = zMin + (1.0 - zMin) * xi0, r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = 2.0 * M_PI * xi1;
    return glm::vec3(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
}

Query datasetQuery(uint64_t seed, int level, int buffer, int i, int r, int n, double radius, QueryKind kind,
                   double mirrorRoughness) {
    Random random(hashKey(hashKey(seed, kQueryDirections, uint64_t(level), uint64_t(buffer)), uint64_t(i), uint64_t(r)));
    Query q;
    const double xi0 = random.uniformDouble(), xi1 = random.uniformDouble();
    q.u = {(i + xi0) / n, 1.0 - (r + xi1) / n};
    const double a = random.uniformDouble(), b = random.uniformDouble();
    const double c = random.uniformDouble(), d = random.uniformDouble();
    q.wi = sampleProjectedDisk(a, b, radius);
    q.wo = sampleProjectedDisk(c, d, radius);
    // Drawn after the uniform query, so a uniform buffer's stream is unchanged.
    if (kind == QueryKind::Grazing) {
        const double e = random.uniformDouble(), f = random.uniformDouble();
        const double g = random.uniformDouble(), h = random.uniformDouble();
        q.wi = sampleCap(e, f, radius);
        q.wo = sampleCap(g, h, radius);
    } else if (kind == QueryKind::Mirror) {
        const double e = random.uniformDouble(), f = random.uniformDouble();
        const glm::vec3 wo = reflectAboutGgxHalfVector(q.wi, mirrorRoughness, e, f);
        if (wo.z > 0.0f && double(wo.x) * wo.x + double(wo.y) * wo.y <= radius * radius) q.wo = wo;
    }
    return q;
}

DatasetReport makeDataset(const DatasetOptions& o) {
    namespace fs = std::filesystem;
    const fs::path target = o.out.has_filename() ? o.out : o.out.parent_path();  // "dir/" names dir
    if (o.heldOutOnly) return addHeldOutBuffers(o, target);
    const fs::path partial = target.string() + ".partial";
    fs::remove_all(partial);
    DatasetReport report;
    try {
        report = writeDataset(o, partial, nullptr);
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(partial, ignored);
        throw;
    }
    fs::remove_all(target);
    fs::rename(partial, target);
    return report;
}

}  // namespace neumip::reference
