#pragma once
// A reference dataset (docs/dataset-format.md) and the level targets the trainer fits: for each
// direction pair and pyramid level s, the σ0 image blurred to σ_s = σ0 · 2^s (docs/conventions.md,
// "Dataset levels").
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "imaging/image.h"
#include "imaging/query_file.h"

namespace neumip::train {

struct DatasetError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct DirectionPair {
    std::filesystem::path image;  // absolute
    glm::vec3 wi{0, 0, 1};
    glm::vec3 wo{0, 0, 1};
    bool validation = false;
};

// docs/dataset-format.md: "images" (one σ0 image per direction pair; levels by blurring) or
// "queries" (every sample its own directions and position; each level rendered at its own
// resolution; held-out pairs as images).
enum class DatasetKind { Images, Queries };

struct QueryFile {
    std::filesystem::path file;  // absolute
    int level = 0;
    int resolution = 0;          // N = R >> level; the file is N x (buffers · N)
};

struct Dataset {
    DatasetKind kind = DatasetKind::Images;
    std::filesystem::path folder;
    std::string name;
    std::string source;       // the material source it was rendered from, as dataset.json says
    int resolution = 0;       // R
    float baseRadius = 0.5f;  // σ0, texels
    std::vector<DirectionPair> pairs;  // queries kind: the held-out pairs only
    int buffers = 0;                   // queries kind: K buffers per level
    int nonUniformBuffers = 0;         // queries kind: the last ones, mirror- or grazing-sampled
    std::vector<QueryFile> queries;    // queries kind: one per level, level order
    int heldOutBuffers = 0;                  // queries kind, version 3: V held-out buffers per level
    std::vector<QueryFile> heldOutQueries;   // one per level when heldOutBuffers > 0
};

// Reads and checks dataset.json (not the images). Throws DatasetError naming the file and field.
Dataset readDataset(const std::filesystem::path& folder);

// Targets of one split: rgb[((pair * levels + s) * R + r) * R + i][0..2], r the file row (top row
// first, v = 1 - (r + 0.5) / R), i the column (u = (i + 0.5) / R).
struct LevelTargets {
    int resolution = 0;
    int levels = 0;
    std::vector<glm::vec3> wi, wo;  // per pair
    std::vector<float> rgb;
    int pairCount() const { return int(wi.size()); }
    const float* at(int pair, int level, int row, int column) const {
        return &rgb[((((size_t(pair) * levels + level) * resolution + row) * resolution) + column) * 3];
    }
};

// The training samples of a query dataset, per level: kQueryValues floats each, in the file's
// channel order (u, v, ωi, ωo, RGB).
inline constexpr int kQueryValues = kQueryChannels;
struct LevelQueries {
    std::vector<std::vector<float>> perLevel;
    // Each level holds `buffers` buffers of equal size; the first `uniformBuffers` are drawn like
    // the held-out pairs (the others are mirror- or grazing-sampled).
    int buffers = 1, uniformBuffers = 1;
    int levels() const { return int(perLevel.size()); }
    int64_t count(int level) const { return int64_t(perLevel[level].size() / kQueryValues); }
    const float* at(int level, int64_t k) const { return &perLevel[level][size_t(k) * kQueryValues]; }
    int64_t uniformCount(int level) const { return count(level) / buffers * uniformBuffers; }
};

struct DatasetTargets {
    LevelTargets train, validation;  // queries kind: train is empty
    LevelQueries queries;            // queries kind only
    // Queries drawn like the uniform training buffers that training never sees (a version-3
    // query dataset's held-out buffers); empty otherwise.
    LevelQueries heldOutQueries;
    bool hasQueries() const { return !queries.perLevel.empty(); }
    bool hasHeldOutQueries() const { return !heldOutQueries.perLevel.empty(); }
};

// The periodic Gaussian blur used for the levels: imaging's periodicGaussianBlur, or an equal
// faster one (train/target_blur.h).
using PeriodicBlur = std::function<Image(const Image&, double sigma)>;

// Reads every image (checking size and values) and blurs it to each level, on `threads` threads;
// for a query dataset also reads and checks the query files of levels 0 .. levels-1.
DatasetTargets buildTargets(const Dataset& dataset, int levels, int threads, const PeriodicBlur& blur = {});

}  // namespace neumip::train
