#pragma once
// A tiny dataset with known structure for the trainer's tests: a Lambertian bump field whose
// albedo is seen through a parallax shift (depth d under the top plane), so both the pyramid and
// the offset have something to learn. Written in the format of docs/dataset-format.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include <glm/glm.hpp>

namespace neumip::test {

struct SyntheticDatasetOptions {
    int resolution = 32;
    int trainPairs = 48;
    int validationPairs = 8;
    int heldOutBuffers = 0;     // > 0: a version-3 dataset with that many held-out buffers per level
    float baseRadius = 0.5f;
    uint32_t seed = 7;
};

// M(u, σ0, ωi, ωo) of the synthetic material: albedo(u_s) · max(0, n(u_s) · ωi) with
// u_s = u + d · ωo.xy / ωo.z (d < 0: the albedo lies below the top plane).
glm::vec3 syntheticRadiance(glm::vec2 uv, glm::vec3 wi, glm::vec3 wo);

// Writes DIR/dataset.json and DIR/images/*.exr; returns DIR.
std::filesystem::path writeSyntheticDataset(const std::filesystem::path& folder,
                                            const SyntheticDatasetOptions& options = {});

struct SyntheticQueryOptions {
    int resolution = 32;
    int levels = 3;
    int buffers = 8;            // K per level
    int validationPairs = 8;
    int heldOutBuffers = 0;     // > 0: a version-3 dataset with that many held-out buffers per level
    float baseRadius = 0.5f;
    uint32_t seed = 7;
};

// The query kind of docs/dataset-format.md for the same material: every pixel its own (ωi, ωo)
// and sub-texel position; level s holds M blurred to σ_s = σ0 · 2^s like the trainer's image
// levels (σ0 itself is the point sample, as in writeSyntheticDataset), by Gaussian quadrature.
std::filesystem::path writeSyntheticQueryDataset(const std::filesystem::path& folder,
                                                 const SyntheticQueryOptions& options = {});

}  // namespace neumip::test

namespace neumip::train {
struct TrainOptions;
}

namespace neumip::test {

// Runs what `neumip-train` runs on the dataset DIR (one iteration, 3 levels, output beside DIR)
// and returns the error message, "" if none. A refused dataset must leave no material behind.
std::string trainError(const std::filesystem::path& dir, const std::function<void(train::TrainOptions&)>& tweak = {});

// An empty folder of that name under the temporary directory, for one test's files.
std::filesystem::path scratchFolder(const char* name);

// The short run of the trainer's smoke tests on the synthetic image dataset written into DIR:
// 4 levels, 400 steps of 4096 queries, quiet, output DIR/synthetic.neumip.
train::TrainOptions shortRunOptions(const std::filesystem::path& dir);

}  // namespace neumip::test
