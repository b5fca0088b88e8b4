// neumip-capture on bad input: a clear message and exit status 1, never a crash.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "material/material.h"
#include "material/test_material.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ProcessResult {
    int status = -1;  // exit status, or -1 if killed by a signal
    std::string output;
};

ProcessResult capture(const fs::path& scene) {
    const std::string command = std::string(NEUMIP_CAPTURE) + " --backend osmesa '" + scene.string() + "' 2>&1";
    ProcessResult run;
    FILE* pipe = popen(command.c_str(), "r");
    std::array<char, 4096> buffer;
    for (size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) run.output.append(buffer.data(), n);
    const int raw = pclose(pipe);
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return run;
}

class CaptureErrors : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / "neumip-capture-cli" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(dir);
        fs::create_directories(dir);
        saveMaterial(makeTestMaterial({.resolution = 16, .levels = 3}), dir / "m.neumip");
    }
    fs::path scene(const json& j) {
        std::ofstream(dir / "scene.json") << j.dump();
        return dir / "scene.json";
    }
    void editMaterial(void (*edit)(json&)) {
        json j = json::parse(std::ifstream(dir / "m.neumip/material.json"));
        edit(j);
        std::ofstream(dir / "m.neumip/material.json") << j.dump();
    }
    void expectError(const json& shot, const std::string& mention) {
        const ProcessResult run = capture(scene(shot));
        EXPECT_EQ(run.status, 1) << run.output;
        EXPECT_NE(run.output.find("neumip-capture: "), std::string::npos) << run.output;
        EXPECT_NE(run.output.find(mention), std::string::npos) << run.output;
    }
    const json good = {{"material", "m.neumip"}, {"width", 8}, {"height", 8}, {"output", "out.png"}};
    fs::path dir;
};

TEST_F(CaptureErrors, GoodSceneWorks) {
    const ProcessResult run = capture(scene(good));
    EXPECT_EQ(run.status, 0) << run.output;
    EXPECT_TRUE(fs::exists(dir / "out.png"));
}

TEST_F(CaptureErrors, MissingMaterialFolder) {
    json s = good;
    s["material"] = "nowhere.neumip";
    expectError(s, "nowhere.neumip: material folder not found");
}

TEST_F(CaptureErrors, BrokenSceneJson) {
    std::ofstream(dir / "scene.json") << "{\"material\": ";
    const ProcessResult run = capture(dir / "scene.json");
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.output.find("not valid JSON"), std::string::npos) << run.output;
}

TEST_F(CaptureErrors, UnknownSceneKey) {
    json s = good;
    s["uvscale"] = 2;
    expectError(s, "\"uvscale\": unknown key");
}

TEST_F(CaptureErrors, BrokenMaterialJson) {
    std::ofstream(dir / "m.neumip/material.json") << "[1, 2";
    expectError(good, "material.json: not valid JSON");
}

TEST_F(CaptureErrors, WrongShapes) {
    editMaterial([](json& j) { j["decoder"]["network"][0]["weight"][0].push_back(0.5); });
    expectError(good, "decoder.network[0].weight[1]\": has 11 columns, row 0 has 12");
}

TEST_F(CaptureErrors, NanWeights) {
    editMaterial([](json& j) { j["offset"]["network"][0]["bias"][3] = "nan"; });
    expectError(good, "offset.network[0].bias[3]");
}

TEST_F(CaptureErrors, UnknownHead) {
    editMaterial([](json& j) { j["decoder"]["head"] = "spectral"; });
    expectError(good, "unknown head \"spectral\"");
}

TEST_F(CaptureErrors, MissingExr) {
    fs::remove(dir / "m.neumip/offset.exr");
    expectError(good, "offset.exr: file not found");
}

TEST_F(CaptureErrors, OutOfRangeSceneValues) {
    json s = good;
    s["light"] = {{"type", "point"}, {"position", {0, 1, 0}}, {"intensity", -3}};
    expectError(s, "light.intensity");
    s = good;
    s["camera"] = {{"position", {0, 1, 0}}, {"target", {0, 1, 0}}};
    expectError(s, "camera.target");
}

}  // namespace
}  // namespace neumip
