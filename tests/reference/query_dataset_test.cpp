// The query kind of dataset (docs/dataset-format.md, "Second kind"): file sizes and channel
// order, sub-texel positions inside their texel, directions unit, above the surface and on the
// disk, a flat white Lambert patch gives cos θi per query, the held-out images equal those of
// an image dataset, and a run that fails leaves nothing under the final name.
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "reference/dataset.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

DatasetOptions flatQueries(const std::filesystem::path& dir) {
    testing::writeHeightImage(dir / "h.exr", 8, [](float, float) { return 0.5f; });
    std::ofstream(dir / "flat.json") << R"({"kind": "heightfield", "height": "h.exr", "height_scale": 0.1, "albedo": [1, 1, 1]})";
    DatasetOptions o;
    o.source = dir / "flat.json";
    o.out = dir / "q";
    o.kind = DatasetKind::Queries;
    o.resolution = 16;
    o.levels = 3;
    o.buffers = 2;
    o.validation = 2;
    o.spp = 1;
    o.bounces = 1;
    o.seed = 3;
    o.threads = 2;
    o.progress = false;
    return o;
}

TEST(QueryDataset, LayoutChannelsAndValues) {
    const auto dir = testing::temporaryFolder("query_dataset");
    const DatasetOptions o = flatQueries(dir);
    makeDataset(o);
    EXPECT_FALSE(std::filesystem::exists(dir / "q.partial"));
    const nlohmann::json index = nlohmann::json::parse(std::ifstream(dir / "q/dataset.json"));
    EXPECT_EQ(index["format"], "neumip-dataset");
    EXPECT_EQ(index["version"], 2);
    EXPECT_EQ(index["kind"], "queries");
    EXPECT_EQ(index["levels"], 3);
    EXPECT_EQ(index["buffers"], 2);
    EXPECT_EQ(index["resolution"], 16);
    EXPECT_EQ(index["max_disk_radius"], kDefaultMaxDiskRadius);
    for (const char* key : {"base_radius", "spp", "bounces", "seed", "directions", "height_scale", "source", "name"})
        EXPECT_TRUE(index.contains(key)) << key;
    ASSERT_EQ(index["queries"].size(), 3u);
    const float radius = float(kDefaultMaxDiskRadius) + 1e-6f;
    for (int s = 0; s < 3; ++s) {
        const auto& q = index["queries"][s];
        EXPECT_EQ(q["file"], "queries/level" + std::to_string(s) + ".exr");
        EXPECT_EQ(q["level"], s);
        const int n = 16 >> s;
        EXPECT_EQ(q["resolution"], n);
        const auto file = dir / "q" / q["file"].get<std::string>();
        auto in = OIIO::ImageInput::open(file.string());
        ASSERT_TRUE(in) << file;
        const std::vector<std::string> names = {"u", "v", "wix", "wiy", "wiz", "wox", "woy", "woz", "M.R", "M.G", "M.B"};
        EXPECT_EQ(in->spec().channelnames, names) << file;
        in->close();
        const Image image = readImage(file);
        ASSERT_EQ(image.width, n);
        ASSERT_EQ(image.height, 2 * n);
        ASSERT_EQ(image.channels, 11);
        for (int row = 0; row < 2 * n; ++row)
            for (int i = 0; i < n; ++i) {
                const int r = row % n;
                const float u = image.at(i, row, 0), v = image.at(i, row, 1);
                EXPECT_GE(u, float(i) / n);
                EXPECT_LE(u, float(i + 1) / n);
                EXPECT_GE(v, 1.0f - float(r + 1) / n);
                EXPECT_LE(v, 1.0f - float(r) / n);
                const glm::vec3 wi(image.at(i, row, 2), image.at(i, row, 3), image.at(i, row, 4));
                const glm::vec3 wo(image.at(i, row, 5), image.at(i, row, 6), image.at(i, row, 7));
                for (const glm::vec3& w : {wi, wo}) {
                    EXPECT_NEAR(glm::length(w), 1.0f, 1e-6f);
                    EXPECT_GT(w.z, 0.0f);
                    EXPECT_LE(glm::length(glm::vec2(w)), radius);
                }
                // Flat white Lambert: M = cos θi whatever the view, the position and the level.
                for (int c = 8; c < 11; ++c) EXPECT_NEAR(image.at(i, row, c), wi.z, 1e-6f) << "level " << s;
            }
    }
    // Queries differ from pixel to pixel (their own directions and positions).
    const Image level0 = readImage(dir / "q/queries/level0.exr");
    EXPECT_NE(level0.at(0, 0, 2), level0.at(1, 0, 2));
    EXPECT_NE(level0.at(0, 0, 2), level0.at(0, 16, 2));

    // Held-out pairs: the images of an image dataset with the same seed and --pairs.
    ASSERT_EQ(index["pairs"].size(), 2u);
    DatasetOptions images = o;
    images.kind = DatasetKind::Images;
    images.pairs = 200;
    images.out = dir / "i";
    images.threads = 1;
    makeDataset(images);
    const nlohmann::json imageIndex = nlohmann::json::parse(std::ifstream(dir / "i/dataset.json"));
    for (int k = 0; k < 2; ++k) {
        const auto& p = index["pairs"][k];
        EXPECT_EQ(p["split"], "validation");
        EXPECT_EQ(p["image"], k == 0 ? "images/0000.exr" : "images/0001.exr");
        EXPECT_EQ(p["wi"], imageIndex["pairs"][200 + k]["wi"]);
        EXPECT_EQ(p["wo"], imageIndex["pairs"][200 + k]["wo"]);
        EXPECT_EQ(readImage(dir / "q" / p["image"].get<std::string>()).pixels,
                  readImage(dir / "i" / imageIndex["pairs"][200 + k]["image"].get<std::string>()).pixels);
    }
}

TEST(QueryDataset, SameDataForAnyThreadCount) {
    const auto dir = testing::temporaryFolder("query_dataset_threads");
    DatasetOptions o = flatQueries(dir);
    o.source = dir / "wool.json";
    std::ofstream(dir / "wool.json") << R"({"kind": "wool_twisted", "twist": 2})";
    o.spp = 2;
    o.threads = 1;
    makeDataset(o);
    o.threads = 2;
    o.out = dir / "q2";
    makeDataset(o);
    for (const char* file : {"queries/level0.exr", "queries/level2.exr", "images/0001.exr"})
        EXPECT_TRUE(readImage(dir / "q" / file).pixels == readImage(dir / "q2" / file).pixels) << file;
}

TEST(QueryDataset, FailedRunLeavesNothingUnderTheFinalName) {
    const auto dir = testing::temporaryFolder("query_dataset_fail");
    DatasetOptions o = flatQueries(dir);
    int files = 0;
    o.fileWritten = [&](const std::filesystem::path&) {
        if (++files == 2) throw std::runtime_error("stopped");
    };
    EXPECT_THROW(makeDataset(o), std::runtime_error);
    EXPECT_EQ(files, 2);
    EXPECT_FALSE(std::filesystem::exists(dir / "q"));
    EXPECT_FALSE(std::filesystem::exists(dir / "q.partial"));
    // A bad source fails before anything is written, with the same guarantee.
    o.fileWritten = {};
    o.source = dir / "missing.json";
    EXPECT_ANY_THROW(makeDataset(o));
    EXPECT_FALSE(std::filesystem::exists(dir / "q"));
}

}  // namespace
}  // namespace neumip::reference
