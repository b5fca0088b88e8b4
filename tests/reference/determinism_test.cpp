// Same seed, same bytes, whatever the number of threads; another seed changes the data. Images
// are compared by their decoded float bits: OpenImageIO stamps each EXR file with the time it
// was written (capDate), which is not part of the data.
#include <cstring>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "reference/dataset.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

std::string bytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string pixelBytes(const std::filesystem::path& file) {
    const Image image = readImage(file);
    std::string out(image.pixels.size() * sizeof(float), '\0');
    std::memcpy(out.data(), image.pixels.data(), out.size());
    return out;
}

TEST(Determinism, SameSeedSameBytes) {
    const auto dir = testing::temporaryFolder("determinism");
    std::ofstream(dir / "wool.json") << R"({"kind": "wool_twisted", "twist": 2})";
    DatasetOptions o;
    o.source = dir / "wool.json";
    o.resolution = 16;
    o.pairs = 3;
    o.validation = 1;
    o.spp = 2;
    o.bounces = 2;
    o.progress = false;
    o.seed = 5;
    o.threads = 1;
    o.out = dir / "a";
    makeDataset(o);
    o.threads = 2;
    o.out = dir / "b";
    makeDataset(o);
    o.seed = 6;
    o.out = dir / "c";
    makeDataset(o);
    EXPECT_EQ(bytes(dir / "a/dataset.json"), bytes(dir / "b/dataset.json"));
    EXPECT_NE(bytes(dir / "a/dataset.json"), bytes(dir / "c/dataset.json"));
    for (const char* image : {"images/0000.exr", "images/0002.exr", "images/0003.exr"}) {
        const std::string a = pixelBytes(dir / "a" / image);
        ASSERT_FALSE(a.empty()) << image;
        EXPECT_TRUE(a == pixelBytes(dir / "b" / image)) << image;  // EXPECT_TRUE: no dump of the bytes
        EXPECT_TRUE(a != pixelBytes(dir / "c" / image)) << image;
    }
}

TEST(Determinism, ValidationPairsAreTheirOwnStream) {
    // Changing the number of held-out pairs leaves the training pairs as they were.
    const auto a = datasetDirections(9, 10, 2, 0.95), b = datasetDirections(9, 10, 7, 0.95);
    for (int k = 0; k < 10; ++k) {
        EXPECT_EQ(a[k].wi, b[k].wi);
        EXPECT_EQ(a[k].wo, b[k].wo);
        EXPECT_FALSE(a[k].validation);
    }
    EXPECT_TRUE(a[10].validation);
    EXPECT_EQ(a[10].wi, b[10].wi);
    for (const auto& p : b) {
        EXPECT_LE(glm::length(glm::vec2(p.wi)), 0.95f + 1e-6f);  // the documented disk, float rounding
        EXPECT_LE(glm::length(glm::vec2(p.wo)), 0.95f + 1e-6f);
        EXPECT_NEAR(glm::length(p.wi), 1.0f, 1e-6f);
    }
}

}  // namespace
}  // namespace neumip::reference
