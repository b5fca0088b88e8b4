// The reference cache key changes with every input of a reference render, and only with those.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "report/reference_cache.h"

using namespace neumip;
namespace fs = std::filesystem;

namespace {

struct KeyFixture : ::testing::Test {
    fs::path dir = fs::temp_directory_path() / fs::path("neumip_report_key_" + std::to_string(::getpid()));
    void SetUp() override {
        fs::create_directories(dir / "code");
        writeFile(dir / "code" / "a.cpp", "int a;");
        writeFile(dir / "source.json", R"({"kind": "cliff", "seed": 1})");
    }
    void TearDown() override { fs::remove_all(dir); }
    static void writeFile(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }
    ReferenceSettings settings() const {
        ReferenceSettings s;
        s.folder = dir / "cache";
        s.rendererCode = dir / "code";
        return s;
    }
    Shot shot() const {
        Shot s;
        s.name = "view";
        s.material = dir / "source.json";
        s.width = s.height = 64;
        return s;
    }
};

}  // namespace

TEST_F(KeyFixture, SameInputsSameKey) {
    EXPECT_EQ(ReferenceCache(settings()).key(shot(), 1), ReferenceCache(settings()).key(shot(), 1));
    Shot renamed = shot();
    renamed.name = "other label";  // a label does not change the image
    EXPECT_EQ(ReferenceCache(settings()).key(shot(), 1), ReferenceCache(settings()).key(renamed, 1));
}

TEST_F(KeyFixture, EveryInputChangesTheKey) {
    const std::string base = ReferenceCache(settings()).key(shot(), 1);
    EXPECT_NE(base, ReferenceCache(settings()).key(shot(), 2));  // seed
    Shot tilted = shot();
    tilted.camera.position.z += 0.1f;
    EXPECT_NE(base, ReferenceCache(settings()).key(tilted, 1));  // the view
    ReferenceSettings more = settings();
    more.spp = 64;
    EXPECT_NE(base, ReferenceCache(more).key(shot(), 1));  // samples
    writeFile(dir / "source.json", R"({"kind": "cliff", "seed": 2})");
    EXPECT_NE(base, ReferenceCache(settings()).key(shot(), 1));  // the source's bytes
    writeFile(dir / "source.json", R"({"kind": "cliff", "seed": 1})");
    EXPECT_EQ(base, ReferenceCache(settings()).key(shot(), 1));
    writeFile(dir / "code" / "a.cpp", "int b;");
    EXPECT_NE(base, ReferenceCache(settings()).key(shot(), 1));  // the renderer's code
}

TEST(ContentKey, SeparatesParts) {
    EXPECT_NE(contentKey({"ab", "c"}), contentKey({"a", "bc"}));
    EXPECT_EQ(contentKey({"ab", "c"}).size(), 16u);
}
