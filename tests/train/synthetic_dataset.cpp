#include "synthetic_dataset.h"

#include <cmath>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "imaging/query_file.h"
#include "train/trainer.h"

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

std::filesystem::path writeSyntheticQueryDataset(const std::filesystem::path& folder, const SyntheticQueryOptions& o) {
    // The held-out pairs: the image kind's writer, then the query files beside them.
    SyntheticDatasetOptions images;
    images.resolution = o.resolution;
    images.trainPairs = 0;
    images.validationPairs = o.validationPairs;
    images.baseRadius = o.baseRadius;
    images.seed = o.seed;
    writeSyntheticDataset(folder, images);
    nlohmann::json doc;
    std::ifstream(folder / "dataset.json") >> doc;

    std::filesystem::create_directories(folder / "queries");
    // One file per level of `buffers` buffers, each query from `rng`.
    auto writeLevels = [&](const std::string& prefix, int buffers, std::mt19937& rng) {
        nlohmann::json files = nlohmann::json::array();
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        for (int s = 0; s < o.levels; ++s) {
            const int N = o.resolution >> s;
            // Extra blur beyond σ0 in level-0 texels, as the trainer blurs held-out images.
            const double sigma0 = o.baseRadius, sigma = sigma0 * std::ldexp(1.0, s);
            const float extra = float(std::sqrt(sigma * sigma - sigma0 * sigma0) / o.resolution);  // periods
            Image file(N, N * buffers, kQueryChannels);
            file.channelNames.assign(kQueryChannelNames.begin(), kQueryChannelNames.end());
            for (int y = 0; y < N * buffers; ++y)
                for (int i = 0; i < N; ++i) {
                    const int r = y % N;
                    const glm::vec2 uv((i + unit(rng)) / N, 1.0f - (r + unit(rng)) / N);
                    const glm::vec3 wi = diskDirection(rng), wo = diskDirection(rng);
                    glm::vec3 m(0.0f);
                    float total = 0.0f;
                    const int taps = s == 0 ? 0 : 4;  // 9x9 taps over ±3 standard deviations
                    for (int a = -taps; a <= taps; ++a)
                        for (int b = -taps; b <= taps; ++b) {
                            const float da = 0.75f * a, db = 0.75f * b, w = std::exp(-0.5f * (da * da + db * db));
                            m += w * syntheticRadiance(uv + extra * glm::vec2(da, db), wi, wo);
                            total += w;
                        }
                    m /= total;
                    const float v[11] = {uv.x, uv.y, wi.x, wi.y, wi.z, wo.x, wo.y, wo.z, m.x, m.y, m.z};
                    for (int c = 0; c < 11; ++c) file.at(i, y, c) = v[c];
                }
            const std::string name = fmt::format("queries/{}{}.exr", prefix, s);
            writeImage(folder / name, file);
            files.push_back({{"file", name}, {"level", s}, {"resolution", N}});
        }
        return files;
    };
    std::mt19937 rng(o.seed + 2000);
    const nlohmann::json queries = writeLevels("level", o.buffers, rng);
    if (o.heldOutBuffers > 0) {
        std::mt19937 heldOutRng(o.seed + 3000);
        doc["held_out_queries"] = writeLevels("held_out_level", o.heldOutBuffers, heldOutRng);
        doc["held_out_buffers"] = o.heldOutBuffers;
    }
    doc["version"] = o.heldOutBuffers > 0 ? 3 : 2;
    doc["kind"] = "queries";
    doc["levels"] = o.levels;
    doc["buffers"] = o.buffers;
    doc["queries"] = queries;
    std::ofstream(folder / "dataset.json") << doc.dump(2) << "\n";
    return folder;
}

}  // namespace neumip::test

namespace neumip::test {

std::string trainError(const std::filesystem::path& dir, const std::function<void(train::TrainOptions&)>& tweak) {
    train::TrainOptions o;
    o.dataset = dir;
    o.out = dir.parent_path() / (dir.filename().string() + ".neumip");
    o.model.levels = 3;
    o.iterations = 1;
    o.batch = 16;
    o.quiet = true;
    o.validationSamplesPerLevel = 4;
    if (tweak) tweak(o);
    try {
        train::train(o);
    } catch (const std::exception& e) {
        EXPECT_FALSE(std::filesystem::exists(o.out)) << "a refused dataset leaves no material behind";
        return e.what();
    }
    return "";
}

std::filesystem::path scratchFolder(const char* name) {
    auto dir = std::filesystem::temp_directory_path() / "neumip-train-tests" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

train::TrainOptions shortRunOptions(const std::filesystem::path& dir) {
    train::TrainOptions o;
    o.dataset = writeSyntheticDataset(dir / "dataset");
    o.out = dir / "synthetic.neumip";
    o.model.levels = 4;
    o.model.offsetLevels = 4;
    o.iterations = 400;
    o.batch = 4096;
    o.quiet = true;
    o.validationSamplesPerLevel = 2048;
    return o;
}

}  // namespace neumip::test
