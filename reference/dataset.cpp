#include "reference/dataset.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "reference/footprint_image.h"
#include "reference/progress.h"
#include "reference/random.h"

namespace neumip::reference {
namespace {

// Stream ids: the training and validation directions and the images' samples never share a
// generator, so adding validation pairs does not change the training pairs.
constexpr uint64_t kTrainDirections = 1, kValidationDirections = 2, kImageSamples = 3;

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

DatasetReport makeDataset(const DatasetOptions& o) {
    const MaterialSource source = loadSource(o.source);
    const PeriodicScene scene(source, o.threads);
    const std::vector<DirectionPair> directions = datasetDirections(o.seed, o.pairs, o.validation, o.maxDiskRadius);
    std::filesystem::create_directories(o.out / "images");

    nlohmann::json index;
    index["format"] = "neumip-dataset";
    index["version"] = 1;
    index["source"] = o.source.generic_string();
    index["name"] = source.name;
    index["resolution"] = o.resolution;
    index["base_radius"] = o.baseRadius;
    index["spp"] = o.spp;
    index["bounces"] = o.bounces;
    index["seed"] = o.seed;
    index["directions"] = "uniform-projected-disk";
    index["max_disk_radius"] = o.maxDiskRadius;
    index["height_scale"] = source.depth;
    index["pairs"] = nlohmann::json::array();

    Progress progress("dataset " + source.name, uint64_t(directions.size()) * o.resolution, o.progress);
    for (size_t k = 0; k < directions.size(); ++k) {
        const DirectionPair& p = directions[k];
        FootprintSettings s;
        s.resolution = o.resolution;
        s.sigma = o.baseRadius;
        s.spp = o.spp;
        s.bounces = o.bounces;
        s.threads = o.threads;
        s.key = hashKey(o.seed, kImageSamples, k);
        const Image image = renderFootprintImage(scene, source, p.wi, p.wo, s, [&](uint64_t rays) { progress.advance(1, rays); });
        char name[32];
        std::snprintf(name, sizeof name, "images/%04zu.exr", k);
        writeImage(o.out / name, image);
        index["pairs"].push_back({{"image", name},
                                  {"wi", {p.wi.x, p.wi.y, p.wi.z}},
                                  {"wo", {p.wo.x, p.wo.y, p.wo.z}},
                                  {"split", p.validation ? "validation" : "train"}});
    }
    progress.finish();
    std::ofstream(o.out / "dataset.json") << index.dump(2) << "\n";
    return {progress.seconds(), progress.rays()};
}

}  // namespace neumip::reference
