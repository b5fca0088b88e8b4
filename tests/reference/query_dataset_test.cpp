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
    o.heldOutBuffers = 2;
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
    EXPECT_EQ(index["version"], 3);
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

// Mirror-sampled buffers: the reflection about a GGX half vector mirrors ωi exactly about h; a
// mirror query keeps its uniform twin's position and ωi; about half of them (GGX slope < α has
// probability 1/2) sit near the mirror configuration (half vector within 0.2 of the normal in
// slope) against ~8 % of independent directions; every direction stays on the disk.
TEST(QueryDataset, MirrorMixtureDirections) {
    const glm::vec3 wi = glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f));
    const glm::vec3 mirrored = reflectAboutGgxHalfVector(wi, 0.2, 0.0, 0.37);
    EXPECT_NEAR(mirrored.x, -wi.x, 1e-6f);
    EXPECT_NEAR(mirrored.y, -wi.y, 1e-6f);
    EXPECT_NEAR(mirrored.z, wi.z, 1e-6f);

    const double radius = kDefaultMaxDiskRadius;
    auto nearMirror = [](const Query& q) {
        const glm::vec3 h = glm::normalize(q.wi + q.wo);
        return std::sqrt(1.0f - h.z * h.z) / h.z < 0.2f;
    };
    int uniformNear = 0, mixtureNear = 0;
    const int n = 64;
    for (int r = 0; r < n; ++r)
        for (int i = 0; i < n; ++i) {
            const Query plain = datasetQuery(7, 0, 1, i, r, n, radius);
            const Query mixed = datasetQuery(7, 0, 1, i, r, n, radius, QueryKind::Mirror, 0.2);
            EXPECT_EQ(mixed.wi, plain.wi);
            EXPECT_EQ(mixed.u, plain.u);
            EXPECT_GT(mixed.wo.z, 0.0f);
            EXPECT_LE(std::hypot(mixed.wo.x, mixed.wo.y), radius + 1e-6);
            EXPECT_NEAR(glm::length(mixed.wo), 1.0f, 1e-5f);
            uniformNear += nearMirror(plain);
            mixtureNear += nearMirror(mixed);
        }
    const double uniformShare = double(uniformNear) / (n * n), mixtureShare = double(mixtureNear) / (n * n);
    EXPECT_LT(uniformShare, 0.12);
    EXPECT_GT(mixtureShare, 0.42);
    EXPECT_LT(mixtureShare, 0.60);
}

// Grazing buffers: uniform in solid angle over the cap, so the share of directions below 20° of
// elevation (z < sin 20°) is (sin 20° − z_min) / (1 − z_min) ≈ 0.27 instead of the projected
// disk's (radius² − cos² 20°) / radius² ≈ 0.108; ωi as well as ωo; all on the disk.
TEST(QueryDataset, GrazingBuffersFavourLowElevations) {
    const double radius = kDefaultMaxDiskRadius, low = std::sin(20.0 * M_PI / 180.0);
    int uniformLow = 0, grazingLow = 0, grazingLowLight = 0;
    const int n = 128;
    for (int r = 0; r < n; ++r)
        for (int i = 0; i < n; ++i) {
            const Query plain = datasetQuery(7, 0, 1, i, r, n, radius);
            const Query grazing = datasetQuery(7, 0, 1, i, r, n, radius, QueryKind::Grazing);
            EXPECT_EQ(grazing.u, plain.u);
            for (const glm::vec3& w : {grazing.wi, grazing.wo}) {
                EXPECT_GT(w.z, 0.0f);
                EXPECT_LE(std::hypot(w.x, w.y), radius + 1e-6);
                EXPECT_NEAR(glm::length(w), 1.0f, 1e-5f);
            }
            uniformLow += plain.wo.z < low;
            grazingLow += grazing.wo.z < low;
            grazingLowLight += grazing.wi.z < low;
        }
    const double zMin = std::sqrt(1.0 - radius * radius), expected = (low - zMin) / (1.0 - zMin);
    EXPECT_NEAR(double(uniformLow) / (n * n), (radius * radius - (1.0 - low * low)) / (radius * radius), 0.015);
    EXPECT_NEAR(double(grazingLow) / (n * n), expected, 0.015);
    EXPECT_NEAR(double(grazingLowLight) / (n * n), expected, 0.015);
}

TEST(QueryDataset, MirrorMixtureIsRecorded) {
    const auto dir = testing::temporaryFolder("query_dataset_mirror");
    DatasetOptions o = flatQueries(dir);
    o.buffers = 4;
    o.queryDirections.mirrorFraction = 0.5;
    makeDataset(o);
    const nlohmann::json index = nlohmann::json::parse(std::ifstream(dir / "q/dataset.json"));
    EXPECT_EQ(index["directions"], "mirror-mixture");
    EXPECT_EQ(index["mirror_fraction"], 0.5);
    EXPECT_EQ(index["mirror_roughness"], 0.2);
    EXPECT_EQ(index["mirror_buffers"], 2);
    // The uniform buffers (the first two) are those of the uniform dataset, bit for bit.
    DatasetOptions plain = flatQueries(dir);
    plain.buffers = 4;
    plain.out = dir / "plain";
    makeDataset(plain);
    for (int s = 0; s < 3; ++s) {
        const std::string file = "queries/level" + std::to_string(s) + ".exr";
        const Image mixed = readImage(dir / "q" / file), uniform = readImage(dir / "plain" / file);
        const size_t half = mixed.pixels.size() / 2;
        EXPECT_TRUE(std::equal(mixed.pixels.begin(), mixed.pixels.begin() + half, uniform.pixels.begin())) << file;
        EXPECT_FALSE(std::equal(mixed.pixels.begin() + half, mixed.pixels.end(), uniform.pixels.begin() + half)) << file;
    }
}

// Held-out buffers (version 3): per level a file of V buffers, drawn like the uniform training
// buffers from streams no training buffer uses, so they are new queries; the training buffers
// are those of a dataset without them, bit for bit.
TEST(QueryDataset, HeldOutBuffersAreNewUniformQueries) {
    const auto dir = testing::temporaryFolder("query_dataset_held_out");
    DatasetOptions o = flatQueries(dir);
    o.heldOutBuffers = 3;
    makeDataset(o);
    DatasetOptions none = flatQueries(dir);
    none.heldOutBuffers = 0;
    none.out = dir / "none";
    makeDataset(none);
    const nlohmann::json index = nlohmann::json::parse(std::ifstream(dir / "q/dataset.json"));
    const nlohmann::json noneIndex = nlohmann::json::parse(std::ifstream(dir / "none/dataset.json"));
    EXPECT_EQ(index["held_out_buffers"], 3);
    EXPECT_FALSE(noneIndex.contains("held_out_buffers"));
    EXPECT_FALSE(noneIndex.contains("held_out_queries"));
    ASSERT_EQ(index["held_out_queries"].size(), 3u);
    const float radius = float(kDefaultMaxDiskRadius) + 1e-6f;
    for (int s = 0; s < 3; ++s) {
        const int n = 16 >> s;
        const auto& entry = index["held_out_queries"][s];
        EXPECT_EQ(entry["file"], "queries/held_out_level" + std::to_string(s) + ".exr");
        EXPECT_EQ(entry["level"], s);
        EXPECT_EQ(entry["resolution"], n);
        const std::string trainFile = "queries/level" + std::to_string(s) + ".exr";
        const Image train = readImage(dir / "q" / trainFile), heldOut = readImage(dir / "q" / entry["file"].get<std::string>());
        EXPECT_EQ(train.pixels, readImage(dir / "none" / trainFile).pixels) << trainFile;
        ASSERT_EQ(heldOut.width, n);
        ASSERT_EQ(heldOut.height, 3 * n);
        ASSERT_EQ(heldOut.channels, 11);
        for (int row = 0; row < 3 * n; ++row)
            for (int i = 0; i < n; ++i) {
                const glm::vec3 wi(heldOut.at(i, row, 2), heldOut.at(i, row, 3), heldOut.at(i, row, 4));
                const glm::vec3 wo(heldOut.at(i, row, 5), heldOut.at(i, row, 6), heldOut.at(i, row, 7));
                for (const glm::vec3& w : {wi, wo}) {
                    EXPECT_NEAR(glm::length(w), 1.0f, 1e-6f);
                    EXPECT_GT(w.z, 0.0f);
                    EXPECT_LE(glm::length(glm::vec2(w)), radius);
                }
                for (int c = 8; c < 11; ++c) EXPECT_NEAR(heldOut.at(i, row, c), wi.z, 1e-6f);
                // No held-out query repeats the training query of the same buffer and pixel.
                if (row < 2 * n) EXPECT_NE(heldOut.at(i, row, 2), train.at(i, row, 2));
            }
    }
}

// --add-held-out: a dataset made without held-out buffers, then given them, equals the dataset
// made with them; a dataset of other settings is refused, naming the field, and left as it was.
TEST(QueryDataset, HeldOutBuffersAddedLaterEqualThoseRenderedWithTheDataset) {
    const auto dir = testing::temporaryFolder("query_dataset_add_held_out");
    DatasetOptions with = flatQueries(dir);
    with.heldOutBuffers = 3;
    with.out = dir / "with";
    makeDataset(with);
    DatasetOptions without = flatQueries(dir);
    without.heldOutBuffers = 0;
    without.out = dir / "later";
    makeDataset(without);
    const std::string before = [&] {
        std::ifstream in(dir / "later/dataset.json");
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();

    DatasetOptions otherSpp = with;
    otherSpp.out = dir / "later";
    otherSpp.heldOutOnly = true;
    otherSpp.spp = 2;
    try {
        makeDataset(otherSpp);
        ADD_FAILURE() << "a dataset of another spp was given held-out buffers";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("\"spp\" is 1, this command gives 2"), std::string::npos) << e.what();
    }
    {
        std::ifstream in(dir / "later/dataset.json");
        EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), before);
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "later/queries/held_out_level0.exr"));
    EXPECT_FALSE(std::filesystem::exists(dir / "later.held_out.partial"));

    DatasetOptions add = with;
    add.out = dir / "later";
    add.heldOutOnly = true;
    makeDataset(add);
    EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "later/dataset.json")),
              nlohmann::json::parse(std::ifstream(dir / "with/dataset.json")));
    for (int s = 0; s < 3; ++s)
        for (const std::string name : {"queries/held_out_level", "queries/level"}) {
            const std::string file = name + std::to_string(s) + ".exr";
            EXPECT_EQ(readImage(dir / "later" / file).pixels, readImage(dir / "with" / file).pixels) << file;
        }
    EXPECT_FALSE(std::filesystem::exists(dir / "later.held_out.partial"));
    try {
        makeDataset(add);
        ADD_FAILURE() << "held-out buffers were added twice";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("\"held_out_buffers\" is already there"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace neumip::reference
