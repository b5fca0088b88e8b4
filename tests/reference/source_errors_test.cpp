// Bad material sources fail with a message that names the file and the field.
#include <cmath>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "test_sources.h"

namespace neumip::reference {
namespace {

class SourceErrors : public ::testing::Test {
protected:
    void SetUp() override {
        // One folder per test: ctest may run the tests of this fixture in parallel.
        dir = testing::temporaryFolder(std::string("errors_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        testing::writeHeightImage(dir / "h.exr", 8, [](float u, float) { return u; });
    }
    // Writes `json` as a source file and expects loading it to fail naming the file and `field`
    // (and `detail`, when given).
    void expectError(const std::string& json, const std::string& field, const std::string& detail = "") {
        const auto file = dir / "source.json";
        std::ofstream(file) << json;
        try {
            loadSource(file);
            ADD_FAILURE() << "no error for " << json;
        } catch (const SourceError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(file.string()), std::string::npos) << message;
            const size_t named = message.find(field + "\": ");  // field "a.b": what (the path ends with the key)
            EXPECT_TRUE(named != std::string::npos && message.find("field \"") < named) << message;
            if (!detail.empty()) {
                EXPECT_NE(message.find(detail), std::string::npos) << message;
            }
        }
    }
    std::filesystem::path dir;
};

TEST_F(SourceErrors, MissingImage) {
    expectError(R"({"kind": "heightfield", "height": "nothing.png", "height_scale": 0.1})", "height", "nothing.png");
}

TEST_F(SourceErrors, WrongImageSize) {
    Image albedo(4, 4, 3, 0.5f);
    writeImage(dir / "albedo.exr", albedo);
    expectError(R"({"kind": "heightfield", "height": "h.exr", "height_scale": 0.1, "albedo": "albedo.exr"})", "albedo", "8 x 8");
    Image wide(8, 4, 1, 0.5f);
    writeImage(dir / "wide.exr", wide);
    expectError(R"({"kind": "heightfield", "height": "wide.exr", "height_scale": 0.1})", "height", "square");
}

TEST_F(SourceErrors, NegativeHeightScale) {
    expectError(R"({"kind": "heightfield", "height": "h.exr", "height_scale": -0.1})", "height_scale");
    expectError(R"({"kind": "heightfield", "height": "h.exr"})", "height_scale", "missing");
}

TEST_F(SourceErrors, NanParameters) {
    // JSON has no NaN literal, so NaN parameters arrive in images.
    Image roughness(8, 8, 1, 0.3f);
    roughness.at(2, 3, 0) = std::numeric_limits<float>::quiet_NaN();
    writeImage(dir / "roughness.exr", roughness);
    expectError(R"({"kind": "heightfield", "height": "h.exr", "height_scale": 0.1, "brdf": {"specular": 0.5, "roughness": "roughness.exr"}})",
                "roughness", "finite");
    testing::writeHeightImage(dir / "nan.exr", 8, [](float u, float) { return u > 0.5f ? std::nanf("") : u; });
    expectError(R"({"kind": "heightfield", "height": "nan.exr", "height_scale": 0.1})", "height", "finite");
    expectError(R"({"kind": "heightfield", "height": "h.exr", "height_scale": 0.1, "albedo": [0.5, 2.0, 0.5]})", "albedo");
}

TEST_F(SourceErrors, UnknownKindAndKeys) {
    expectError(R"({"kind": "velvet"})", "kind", "velvet");
    expectError(R"({"name": "x"})", "kind", "missing");
    expectError(R"({"kind": "wool", "warp_albdo": [1, 0, 0]})", "warp_albdo", "unknown");
    expectError(R"({"kind": "wool_twisted", "twist": 2.5})", "twist", "integer");
    expectError(R"({"kind": "heightfield", "height": "h.exr", "height_scale": 0.1, "brdf": {"roughnes": 0.2}})", "roughnes");
}

TEST_F(SourceErrors, NotJson) {
    const auto file = dir / "broken.json";
    std::ofstream(file) << "{\"kind\": ";
    try {
        loadSource(file);
        ADD_FAILURE() << "no error";
    } catch (const SourceError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace neumip::reference
