#pragma once
// `neumip-reference dataset`: direction pairs (ωi, ωo) drawn uniformly on the projected disk
// |xy| <= max_disk_radius, one σ0 image of one period per pair, and the JSON index of
// docs/dataset-format.md. Training and validation pairs come from separate seeded streams.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace neumip::reference {

struct DatasetOptions {
    std::filesystem::path source;   // as given (recorded verbatim in dataset.json)
    std::filesystem::path out;
    int resolution = 256;
    int pairs = 200;                // training pairs
    int validation = 40;            // held-out pairs
    int spp = 16;
    int bounces = 1;
    uint64_t seed = 1;
    int threads = 1;
    double baseRadius = 0.5;        // σ0, texels
    double maxDiskRadius = 0.95;
    bool progress = true;
};

struct DirectionPair {
    glm::vec3 wi, wo;
    bool validation = false;
};

// Uniform on the projected disk of radius `radius` (so |xy| <= radius, z = sqrt(1 - |xy|²)).
glm::vec3 sampleProjectedDisk(double xi0, double xi1, double radius);
// The pairs of a dataset: `pairs` training pairs then `validation` held-out ones.
std::vector<DirectionPair> datasetDirections(uint64_t seed, int pairs, int validation, double radius);

struct DatasetReport {
    double seconds = 0.0;
    uint64_t rays = 0;
};
DatasetReport makeDataset(const DatasetOptions& options);

}  // namespace neumip::reference
