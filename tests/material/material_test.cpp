// The material format (NEUMIP.md §6): round trip, orientation on disk, and clear errors that
// name the file and the field for everything that does not fit.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "material/material.h"
#include "material/test_material.h"
#include "material/texture_io.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "neumip-material-test" / name;
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    return dir;
}

fs::path savedTestMaterial(const std::string& name, bool half = true) {
    const fs::path dir = scratch(name);
    saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3}), dir, half);
    return dir;
}

json readJson(const fs::path& file) { return json::parse(std::ifstream(file)); }
void writeJson(const fs::path& file, const json& j) { std::ofstream(file) << j.dump(1); }

// Loading must fail with a MaterialError whose message names `file` and contains `field`.
void expectLoadError(const fs::path& folder, const std::string& file, const std::string& field) {
    try {
        loadMaterial(folder);
        FAIL() << "loading " << folder << " should have failed (" << field << ")";
    } catch (const MaterialError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(file), std::string::npos) << message;
        EXPECT_NE(message.find(field), std::string::npos) << message;
    }
}

TEST(Material, FloatRoundTripIsExact) {
    const Material original = makeTestMaterial({.resolution = 16, .levels = 3});
    const fs::path dir = scratch("roundtrip");
    saveMaterial(original, dir, /*half=*/false);
    const Material loaded = loadMaterial(dir);
    ASSERT_EQ(loaded.pyramid.levelCount(), 3);
    for (int s = 0; s < 3; ++s) EXPECT_EQ(loaded.pyramid.levels[s].texels, original.pyramid.levels[s].texels) << "level " << s;
    ASSERT_TRUE(loaded.offset);
    EXPECT_EQ(loaded.offset->texture.levels[0].texels, original.offset->texture.levels[0].texels);
    for (size_t k = 0; k < original.decoder.layers.size(); ++k) {
        EXPECT_EQ(loaded.decoder.layers[k].weight, original.decoder.layers[k].weight);
        EXPECT_EQ(loaded.decoder.layers[k].bias, original.decoder.layers[k].bias);
    }
    EXPECT_EQ(loaded.offset->network.layers.back().bias, original.offset->network.layers.back().bias);
}

TEST(Material, HalfRoundTripStaysWithinHalfPrecision) {
    const Material original = makeTestMaterial({.resolution = 16, .levels = 3});
    const Material loaded = loadMaterial(savedTestMaterial("half"));
    for (size_t k = 0; k < original.pyramid.levels[0].texels.size(); ++k) {
        const float a = original.pyramid.levels[0].texels[k];
        EXPECT_NEAR(loaded.pyramid.levels[0].texels[k], a, std::abs(a) * 1.0f / 1024.0f + 1e-7f);  // half: 10-bit mantissa
    }
}

TEST(Material, FileRowsRunTopDownWithVUp) {
    // A texel marked at (u, v) = texel (i=1, j=0) in memory (v-up rows) is the bottom file row.
    Material m = makeTestMaterial({.resolution = 4, .levels = 1, .offset = false});
    for (float& t : m.pyramid.levels[0].texels) t = 0.0f;
    m.pyramid.levels[0].at(1, 0, 0) = 1.0f;
    const fs::path dir = scratch("orientation");
    saveMaterial(m, dir, false);
    const Image file = readImage(dir / "pyramid.exr");
    EXPECT_EQ(file.at(1, 3, 0), 1.0f);  // file row 3 of 4 = the bottom = v in [0, 1/4)
    EXPECT_EQ(file.at(1, 0, 0), 0.0f);
}

TEST(Material, CommittedTestMaterialEqualsTheGenerator) {
    const Material committed = loadMaterial(fs::path(NEUMIP_SOURCE_DIR) / "tests/goldens/test.neumip");
    // Same generator options as scripts/update-goldens.sh (the defaults).
    const Material fresh = [] {
        const fs::path dir = scratch("generated-defaults");
        saveMaterial(makeTestMaterial(), dir);
        return loadMaterial(dir);
    }();
    ASSERT_EQ(committed.pyramid.levelCount(), fresh.pyramid.levelCount());
    for (int s = 0; s < committed.pyramid.levelCount(); ++s)
        EXPECT_EQ(committed.pyramid.levels[s].texels, fresh.pyramid.levels[s].texels);
    EXPECT_EQ(committed.decoder.layers[0].weight, fresh.decoder.layers[0].weight);
}

TEST(MaterialErrors, MissingFolderAndFiles) {
    expectLoadError(scratch("does-not-exist"), "does-not-exist", "not found");
    const fs::path noJson = savedTestMaterial("no-json");
    fs::remove(noJson / "material.json");
    expectLoadError(noJson, "material.json", "not found");
    const fs::path noExr = savedTestMaterial("no-exr");
    fs::remove(noExr / "pyramid.exr");
    expectLoadError(noExr, "pyramid.exr", "not found");
}

TEST(MaterialErrors, BrokenJson) {
    const fs::path dir = savedTestMaterial("broken-json");
    std::ofstream(dir / "material.json") << "{\"format\": \"neumip-material\", ";
    expectLoadError(dir, "material.json", "not valid JSON");
}

// One edit of a saved material's material.json and the field its error must name.
struct JsonEdit {
    const char* name;
    void (*edit)(json&);
    const char* field;
};

// The test material saved under `prefix` + the edit's name, with the edit applied.
fs::path savedWithEdit(const std::string& prefix, const JsonEdit& e) {
    const fs::path dir = savedTestMaterial(prefix + e.name);
    json j = readJson(dir / "material.json");
    e.edit(j);
    writeJson(dir / "material.json", j);
    return dir;
}

TEST(MaterialErrors, FieldsThatDoNotFit) {
    const JsonEdit cases[] = {
        {"format", [](json& j) { j["format"] = "something-else"; }, "format"},
        {"missing-decoder", [](json& j) { j.erase("decoder"); }, "decoder"},
        {"unknown-head", [](json& j) { j["decoder"]["head"] = "rgb_exp"; }, "decoder.head"},
        // JSON has no NaN: a string where a number belongs is refused by the reader.
        {"string-weight", [](json& j) { j["decoder"]["network"][1]["weight"][2][3] = "NaN"; }, "decoder.network[1].weight[2][3]"},
        {"short-row", [](json& j) { j["decoder"]["network"][0]["weight"][1].erase(0); }, "decoder.network[0].weight[1]"},
        {"bias-size", [](json& j) { j["decoder"]["network"][2]["bias"].erase(0); }, "decoder.network[2].bias"},
        {"layer-chain", [](json& j) { for (json& row : j["decoder"]["network"][2]["weight"]) row.erase(0); }, "decoder.network[2].weight"},
        {"decoder-inputs", [](json& j) { j["decoder"]["network"].erase(0); }, "decoder.network[0].weight"},
        {"channels", [](json& j) { j["pyramid"]["channels"] = 8; }, "pyramid.channels"},
        {"levels", [](json& j) { j["pyramid"]["levels"] = 9; }, "pyramid.levels"},
        {"resolution-pot", [](json& j) { j["pyramid"]["resolution"] = 12; }, "pyramid.resolution"},
        {"resolution-mismatch", [](json& j) { j["pyramid"]["resolution"] = 32; }, "pyramid.resolution"},
        {"base-radius", [](json& j) { j["base_radius"] = -1.0; }, "base_radius"},
        {"offset-inputs", [](json& j) { j["offset"]["channels"] = 3; }, "offset.channels"},
        {"min-cos", [](json& j) { j["offset"]["min_cos"] = 0.0; }, "offset.min_cos"},
    };
    for (const JsonEdit& c : cases) {
        SCOPED_TRACE(c.name);
        expectLoadError(savedWithEdit("field-", c), "", c.field);
    }
}

// A finite double beyond float range becomes +-infinity as a float: the JSON reader passes it,
// and the finite checks of the networks (validateMaterial, run by loadMaterial) must refuse it.
TEST(MaterialErrors, WeightsThatOverflowFloat) {
    const JsonEdit cases[] = {
        {"decoder-weight", [](json& j) { j["decoder"]["network"][1]["weight"][2][3] = 1e300; }, "decoder.network[1].weight"},
        {"offset-bias", [](json& j) { j["offset"]["network"][0]["bias"][0] = -1e300; }, "offset.network[0].bias"},
    };
    for (const JsonEdit& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path dir = savedWithEdit("overflow-", c);
        expectLoadError(dir, "material.json", c.field);
        expectLoadError(dir, "material.json", "NaN or infinity");  // the finite check, not the JSON reader
    }
}

// validateMaterial (called by saveMaterial and loadMaterial) on a real NaN or infinity in memory.
void expectInvalid(const Material& m, const std::string& field) {
    try {
        validateMaterial(m, "in-memory");
        FAIL() << "validateMaterial should have refused " << field;
    } catch (const MaterialError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("in-memory"), std::string::npos) << message;
        EXPECT_NE(message.find(field), std::string::npos) << message;
        EXPECT_NE(message.find("NaN or infinity"), std::string::npos) << message;
    }
    EXPECT_THROW(saveMaterial(m, scratch("refused-" + std::to_string(std::hash<std::string>{}(field))), false), MaterialError);
}

TEST(MaterialErrors, NonFiniteWeightsInMemory) {
    const Material good = makeTestMaterial({.resolution = 8, .levels = 2});
    EXPECT_NO_THROW(validateMaterial(good, "in-memory"));
    struct Case {
        const char* field;
        void (*edit)(Material&);
    };
    const Case cases[] = {
        {"decoder.network[1].weight", [](Material& m) { m.decoder.layers[1].weight[7] = std::nanf(""); }},
        {"decoder.network[0].bias", [](Material& m) { m.decoder.layers[0].bias[2] = INFINITY; }},
        {"decoder.network[2].weight", [](Material& m) { m.decoder.layers[2].weight[0] = -INFINITY; }},
        {"offset.network[1].weight", [](Material& m) { m.offset->network.layers[1].weight[3] = INFINITY; }},
        {"offset.network[0].bias", [](Material& m) { m.offset->network.layers[0].bias[1] = std::nanf(""); }},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.field);
        Material m = good;
        c.edit(m);
        expectInvalid(m, c.field);
    }
}

// A NaN or infinity in a latent texture, written into the EXR by saveMaterial (OpenImageIO), must
// be refused by loadMaterial with the file, the level and the texel.
TEST(MaterialErrors, NonFiniteTexelsInExr) {
    struct Case {
        const char* name;
        bool half;
        bool offsetTexture;
        int level;
        size_t index;  // into the level's texels
        float value;
    };
    const Case cases[] = {
        {"pyramid-nan-float", false, false, 1, 5, std::nanf("")},
        {"pyramid-nan-half", true, false, 1, 5, std::nanf("")},
        {"pyramid-inf-float", false, false, 0, 17, INFINITY},
        {"pyramid-inf-half", true, false, 0, 17, -INFINITY},
        {"offset-inf-float", false, true, 0, 3, INFINITY},
        {"offset-nan-half", true, true, 0, 3, std::nanf("")},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Material m = makeTestMaterial({.resolution = 8, .levels = 2});
        LatentPyramid& p = c.offsetTexture ? m.offset->texture : m.pyramid;
        p.levels[c.level].texels[c.index] = c.value;
        const fs::path dir = scratch(std::string("texel-") + c.name);
        saveMaterial(m, dir, c.half);  // validates the networks only: the texel reaches the file
        const std::vector<Texture> file = readMipmappedExr(dir / (c.offsetTexture ? "offset.exr" : "pyramid.exr"));
        ASSERT_GT(file.size(), size_t(c.level));
        bool written = false;
        for (float v : file[c.level].texels) written = written || !std::isfinite(v);
        ASSERT_TRUE(written) << "the EXR holds no NaN or infinity";
        const std::string where = fmt::format("MIP level {} texel {} channel {}", c.level, c.index / p.channels, c.index % p.channels);
        expectLoadError(dir, c.offsetTexture ? "offset.exr" : "pyramid.exr", where);
    }
}

}  // namespace
}  // namespace neumip
