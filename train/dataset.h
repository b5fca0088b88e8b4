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

struct Dataset {
    std::filesystem::path folder;
    std::string name;
    std::string source;       // the material source it was rendered from, as dataset.json says
    int resolution = 0;       // R
    float baseRadius = 0.5f;  // σ0, texels
    std::vector<DirectionPair> pairs;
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

struct DatasetTargets {
    LevelTargets train, validation;
};

// The periodic Gaussian blur used for the levels: imaging's periodicGaussianBlur, or an equal
// faster one (train/target_blur.h).
using PeriodicBlur = std::function<Image(const Image&, double sigma)>;

// Reads every image (checking size and values) and blurs it to each level, on `threads` threads.
DatasetTargets buildTargets(const Dataset& dataset, int levels, int threads, const PeriodicBlur& blur = {});

}  // namespace neumip::train
