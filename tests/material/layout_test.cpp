// The model layout in the file (material/layout.h, NEUMIP.md §5-6): version 2 declares the
// decoder's direction inputs and the factored-out cosine; version 1 files keep loading with the
// defaults; version 3 adds the offset's fixed-point steps (older files: 1); version 4 the light read
// (one scale), version 5 its list of scales, version 6 the offset march; unknown keys are refused.
#include <filesystem>
#include <fstream>
#include <functional>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "material/material.h"
#include "material/test_material.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("neumip-layout-test-" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    return dir;
}

json readJson(const fs::path& file) { return json::parse(std::ifstream(file)); }
void writeJson(const fs::path& file, const json& j) { std::ofstream(file) << j.dump(1); }

std::string loadError(const fs::path& folder) {
    try {
        loadMaterial(folder);
    } catch (const MaterialError& e) {
        return e.what();
    }
    return "";
}

// Writes `good` changed by `edit` as DIR/material.json and expects the load to be refused with a
// message naming the file and `field`.
void expectRefused(const fs::path& dir, const json& good, const std::function<void(json&)>& edit, const std::string& field) {
    json j = good;
    edit(j);
    writeJson(dir / "material.json", j);
    const std::string message = loadError(dir);
    EXPECT_NE(message.find((dir / "material.json").string()), std::string::npos) << message;
    EXPECT_NE(message.find(field), std::string::npos) << field << ": " << message;
}

TEST(MaterialLayout, Version2RoundTripsInputsAndCosineFactor) {
    TestMaterialOptions o{.resolution = 16, .levels = 3};
    o.decoderLayout.directions = {DirectionInput::Half, DirectionInput::Wi, DirectionInput::Wo};
    o.decoderLayout.cosineFactored = true;
    const fs::path dir = scratch("v2");
    saveMaterial(makeTestMaterial(o), dir, false);
    const json j = readJson(dir / "material.json");
    EXPECT_EQ(j["version"], kMaterialVersion);
    EXPECT_FALSE(j["decoder"].contains("light_read")) << "written only when the layout has one";
    EXPECT_EQ(j["decoder"]["inputs"], json::array({"half", "wi", "wo"}));
    EXPECT_EQ(j["decoder"]["cosine_factored"], true);
    const Material m = loadMaterial(dir);
    EXPECT_EQ(m.decoderLayout, o.decoderLayout);
    EXPECT_EQ(m.decoder.inputs(), 6 + 7);
}

TEST(MaterialLayout, Version3RoundTripsOffsetSteps) {
    const fs::path dir = scratch("v3");
    saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3, .offsetSteps = 2}), dir, false);
    EXPECT_EQ(readJson(dir / "material.json")["offset"]["steps"], 2);
    EXPECT_EQ(loadMaterial(dir).offset->steps, 2);
}

TEST(MaterialLayout, Version5RoundTripsTheLightReads) {
    TestMaterialOptions o{.resolution = 16, .levels = 3};
    o.decoderLayout.lightRead = LightRead{{0.25f, 0.5f, 1.0f}, 0.25f};
    const fs::path dir = scratch("v5");
    saveMaterial(makeTestMaterial(o), dir, false);
    const json j = readJson(dir / "material.json");
    EXPECT_EQ(j["version"], kMaterialVersion);
    EXPECT_EQ(j["decoder"]["light_read"]["scales"], json::array({0.25, 0.5, 1.0}));
    EXPECT_EQ(j["decoder"]["light_read"]["min_cos"], 0.25);
    const Material m = loadMaterial(dir);
    EXPECT_EQ(m.decoderLayout, o.decoderLayout);
    EXPECT_EQ(m.decoder.inputs(), 4 + 4 * 7) << "directions, then the first lookup and three light reads of the 7 channels";
}

TEST(MaterialLayout, Version4HoldsOneLightRead) {
    TestMaterialOptions o{.resolution = 16, .levels = 3};
    o.decoderLayout.lightRead = LightRead{{0.75f}, 0.25f};
    const fs::path dir = scratch("v4");
    saveMaterial(makeTestMaterial(o), dir, false);
    json j = readJson(dir / "material.json");
    j["version"] = 4;
    j["decoder"]["light_read"] = {{"scale", 0.75}, {"min_cos", 0.25}};
    writeJson(dir / "material.json", j);
    const Material m = loadMaterial(dir);
    EXPECT_EQ(m.decoderLayout, o.decoderLayout);
    EXPECT_EQ(m.decoder.inputs(), 4 + 2 * 7) << "directions, then two lookups of the 7 channels";
    // The shipped version-4 materials load with their one scale.
    const Material shipped = loadMaterial(fs::path(NEUMIP_SOURCE_DIR) / "materials/wool.neumip");
    ASSERT_TRUE(shipped.decoderLayout.lightRead);
    EXPECT_EQ(shipped.decoderLayout.lightRead->scales, std::vector<float>{0.5f});
}

TEST(MaterialLayout, RefusesALightReadThatDoesNotFit) {
    TestMaterialOptions o{.resolution = 16, .levels = 3};
    o.decoderLayout.lightRead = LightRead{{0.5f, 1.0f}, 0.2f};
    const fs::path dir = scratch("v5-bad");
    saveMaterial(makeTestMaterial(o), dir, false);
    const json good = readJson(dir / "material.json");
    auto refused = [&](const std::function<void(json&)>& edit, const std::string& field) { expectRefused(dir, good, edit, field); };
    refused([](json& j) { j["version"] = 3; }, "\"decoder.light_read\": unknown key");
    refused([](json& j) { j["version"] = 4; }, "\"decoder.light_read.scales\": unknown key");
    refused([](json& j) { j["decoder"]["light_read"]["min_cos"] = 0.0; }, "decoder.light_read.min_cos");
    refused([](json& j) { j["decoder"]["light_read"]["scales"][1] = 0.0; }, "decoder.light_read.scales");
    refused([](json& j) { j["decoder"]["light_read"]["scales"][0] = "half"; }, "decoder.light_read.scales[0]");
    refused([](json& j) { j["decoder"]["light_read"]["scales"] = 0.5; }, "decoder.light_read.scales");
    refused([](json& j) { j["decoder"]["light_read"]["scales"] = json::array(); }, "decoder.light_read.scales");
    refused([](json& j) { j["decoder"]["light_read"]["scales"] = json::array({0.1, 0.2, 0.3, 0.4, 0.5}); },
            "decoder.light_read.scales");
    refused([](json& j) { j["decoder"]["light_read"]["steps"] = 2; }, "\"decoder.light_read.steps\": unknown key");
    // The decoder's first layer must take every lookup.
    refused([](json& j) { j["decoder"]["light_read"]["scales"] = json::array({0.5}); }, "decoder.network[0].weight");
    refused([](json& j) { j["decoder"].erase("light_read"); }, "decoder.network[0].weight");
    // Without the offset module there is no depth to follow.
    TestMaterialOptions noOffset = o;
    noOffset.offset = false;
    EXPECT_THROW(saveMaterial(makeTestMaterial(noOffset), scratch("v5-no-offset"), false), MaterialError);
}

TEST(MaterialLayout, Version6RoundTripsTheMarch) {
    const fs::path dir = scratch("v6");
    saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3, .marchSamples = 12, .marchDepth = 0.25f}), dir, false);
    const json j = readJson(dir / "material.json");
    EXPECT_EQ(j["version"], 6);
    EXPECT_EQ(j["offset"]["march"]["samples"], 12);
    EXPECT_EQ(j["offset"]["march"]["depth"], 0.25);
    const Material m = loadMaterial(dir);
    ASSERT_TRUE(m.offset->march);
    EXPECT_EQ(m.offset->march->samples, 12);
    EXPECT_EQ(m.offset->march->depth, 0.25f);
    // Without a march nothing is written; a shipped version-4 file has none, the shipped height
    // fields and wool_twisted (version 6) march.
    const fs::path none = scratch("v6-none");
    saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3}), none, false);
    EXPECT_FALSE(readJson(none / "material.json")["offset"].contains("march"));
    const fs::path shipped = fs::path(NEUMIP_SOURCE_DIR) / "materials";
    EXPECT_EQ(readJson(shipped / "wool.neumip/material.json")["version"], 4);
    EXPECT_FALSE(loadMaterial(shipped / "wool.neumip").offset->march);
    for (const char* name : {"cliff.neumip", "cobbles.neumip", "specular.neumip", "wool_twisted.neumip"}) {
        const Material marched = loadMaterial(shipped / name);
        const json file = readJson(shipped / name / "material.json")["offset"]["march"];
        ASSERT_TRUE(marched.offset->march) << name;
        EXPECT_EQ(marched.offset->march->samples, file["samples"].get<int>()) << name;
        EXPECT_EQ(marched.offset->march->depth, file["depth"].get<float>()) << name;
    }
}

TEST(MaterialLayout, RefusesAMarchThatDoesNotFit) {
    const fs::path dir = scratch("v6-bad");
    saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3, .marchSamples = 8}), dir, false);
    const json good = readJson(dir / "material.json");
    auto refused = [&](const std::function<void(json&)>& edit, const std::string& field) { expectRefused(dir, good, edit, field); };
    refused([](json& j) { j["version"] = 5; }, "\"offset.march\": unknown key");
    refused([](json& j) { j["offset"]["march"]["samples"] = 0; }, "offset.march.samples");
    refused([](json& j) { j["offset"]["march"]["samples"] = kMaxMarchSamples + 1; }, "offset.march.samples");
    refused([](json& j) { j["offset"]["march"]["samples"] = 2.5; }, "offset.march.samples");
    refused([](json& j) { j["offset"]["march"]["depth"] = 0.0; }, "offset.march.depth");
    refused([](json& j) { j["offset"]["march"]["depth"] = 1.5; }, "offset.march.depth");
    refused([](json& j) { j["offset"]["march"].erase("depth"); }, "offset.march.depth");
    refused([](json& j) { j["offset"]["march"]["steps"] = 2; }, "\"offset.march.steps\": unknown key");
    refused([](json& j) { j["offset"]["steps"] = 2; }, "offset.march");
}

TEST(MaterialLayout, Version2MeansOneOffsetStep) {
    const fs::path dir = scratch("v2-steps");
    saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3, .offsetSteps = 2}), dir, false);
    json j = readJson(dir / "material.json");
    j["version"] = 2;
    j["offset"].erase("steps");
    writeJson(dir / "material.json", j);
    EXPECT_EQ(loadMaterial(dir).offset->steps, 1);
}

TEST(MaterialLayout, Version1MeansWiWoAndNoFactor) {
    const fs::path dir = scratch("v1");
    saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3}), dir, false);
    json j = readJson(dir / "material.json");
    j["version"] = 1;
    j["offset"].erase("steps");
    j["decoder"].erase("inputs");
    j["decoder"].erase("cosine_factored");
    writeJson(dir / "material.json", j);
    const Material m = loadMaterial(dir);
    EXPECT_EQ(m.decoderLayout, DecoderLayout{});
    // The shipped materials of the previous format load too.
    EXPECT_NO_THROW(loadMaterial(fs::path(NEUMIP_SOURCE_DIR) / "tests/goldens/test.neumip"));
}

TEST(MaterialLayout, RefusesWhatDoesNotFit) {
    const fs::path dir = scratch("bad");
    saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3}), dir, false);
    const json good = readJson(dir / "material.json");
    auto refused = [&](const std::function<void(json&)>& edit, const std::string& field) { expectRefused(dir, good, edit, field); };
    refused([](json& j) { j["colour"] = 1; }, "\"colour\": unknown key");
    refused([](json& j) { j["decoder"]["input"] = json::array({"wi"}); }, "\"decoder.input\": unknown key");
    refused([](json& j) { j["pyramid"]["mips"] = 3; }, "\"pyramid.mips\": unknown key");
    refused([](json& j) { j["offset"]["mincos"] = 0.6; }, "\"offset.mincos\": unknown key");
    refused([](json& j) { j["decoder"]["inputs"] = json::array({"wi", "view"}); }, "decoder.inputs[1]");
    refused([](json& j) { j["decoder"]["inputs"] = json::array({"wi"}); }, "decoder.network[0].weight");
    refused([](json& j) { j["decoder"]["inputs"] = json::array(); }, "decoder.inputs");
    refused([](json& j) { j["decoder"]["cosine_factored"] = "yes"; }, "decoder.cosine_factored");
    refused([](json& j) { j["decoder"].erase("cosine_factored"); }, "decoder.cosine_factored");
    refused([](json& j) { j["version"] = kMaterialVersion + 1; }, "\"version\"");
    refused([](json& j) { j["offset"]["steps"] = 0; }, "offset.steps");
    refused([](json& j) { j["offset"]["steps"] = kMaxOffsetSteps + 1; }, "offset.steps");
    refused([](json& j) { j["offset"].erase("steps"); }, "offset.steps");
    refused([](json& j) { j["version"] = 2; }, "\"offset.steps\": unknown key");
}

}  // namespace
}  // namespace neumip
