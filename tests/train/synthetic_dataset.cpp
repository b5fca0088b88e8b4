#include "synthetic_dataset.h"

#include <cmath>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "imaging/image.h"

namespace neumip::test {
namespace {

constexpr float kTwoPi = 6.28318530718f;
constexpr float kDepth = -0.03f;  // periods below the top plane: up to ~3 texels of parallax at R = 32

// Uniform on the projected disk of radius 0.95 (like the reference datasets), z > 0.
glm::vec3 diskDirection(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const float r = 0.95f * std::sqrt(unit(rng)), phi = kTwoPi * unit(rng);
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(1.0f - r * r)};
}

}  // namespace

glm::vec3 syntheticRadiance(glm::vec2 uv, glm::vec3 wi, glm::vec3 wo) {
    const glm::vec2 s = uv + kDepth * glm::vec2(wo.x, wo.y) / wo.z;
    const float a = std::sin(kTwoPi * s.x), b = std::sin(kTwoPi * 2.0f * s.y);
    const glm::vec3 albedo(0.45f + 0.35f * a * b, 0.5f + 0.3f * std::cos(kTwoPi * (s.x + s.y)), 0.4f + 0.2f * a);
    // Height h = 0.02 sin(2π u) sin(4π v); normal (-∂h/∂u, -∂h/∂v, 1) normalised.
    const float hu = 0.02f * kTwoPi * std::cos(kTwoPi * s.x) * b;
    const float hv = 0.02f * 2.0f * kTwoPi * a * std::cos(kTwoPi * 2.0f * s.y);
    const glm::vec3 n = glm::normalize(glm::vec3(-hu, -hv, 1.0f));
    return albedo * std::max(0.0f, glm::dot(n, wi));
}

std::filesystem::path writeSyntheticDataset(const std::filesystem::path& folder, const SyntheticDatasetOptions& o) {
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder / "images");
    std::mt19937 train(o.seed), validation(o.seed + 1000);
    nlohmann::json pairs = nlohmann::json::array();
    const int R = o.resolution;
    for (int k = 0; k < o.trainPairs + o.validationPairs; ++k) {
        const bool held = k >= o.trainPairs;
        std::mt19937& rng = held ? validation : train;
        const glm::vec3 wi = diskDirection(rng), wo = diskDirection(rng);
        Image image(R, R, 3);
        for (int r = 0; r < R; ++r)
            for (int i = 0; i < R; ++i) {
                const glm::vec2 uv((i + 0.5f) / R, 1.0f - (r + 0.5f) / R);
                const glm::vec3 m = syntheticRadiance(uv, wi, wo);
                for (int c = 0; c < 3; ++c) image.at(i, r, c) = m[c];
            }
        const std::string name = fmt::format("images/{:04}.exr", k);
        writeImage(folder / name, image);
        pairs.push_back({{"image", name},
                         {"wi", {wi.x, wi.y, wi.z}},
                         {"wo", {wo.x, wo.y, wo.z}},
                         {"split", held ? "validation" : "train"}});
    }
    nlohmann::json doc = {{"format", "neumip-dataset"}, {"version", 1}, {"source", "sources/synthetic.json"},
                          {"name", "synthetic"}, {"resolution", R}, {"base_radius", o.baseRadius},
                          {"spp", 1}, {"bounces", 0}, {"seed", o.seed},
                          {"directions", "uniform-projected-disk"}, {"max_disk_radius", 0.95},
                          {"pairs", pairs}};
    std::ofstream(folder / "dataset.json") << doc.dump(2) << "\n";
    return folder;
}

}  // namespace neumip::test
