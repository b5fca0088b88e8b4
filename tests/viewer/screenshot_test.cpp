// neumip-view under Xvfb: it starts, renders a few frames, writes a scripted screenshot and exits
// 0, and what it shows equals neumip-capture's image of the same scene.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "imaging/metrics.h"
#include "material/test_material.h"
#include "../render/image_checks.h"
#include "xvfb_run.h"

namespace fs = std::filesystem;
using namespace neumip;
using neumip::test::haveXvfb, neumip::test::readText, neumip::test::run, neumip::test::underXvfb;

namespace {

// Both images are 8-bit PNGs made by the same Renderer and the same display transform; they come
// from different GL contexts (a GLX window under Xvfb, a headless EGL or OSMesa context) and, for
// the window, from the GLSL display shader instead of imaging/tonemap.cpp. Float rounding in
// those paths may differ by an ulp, which moves a value across an 8-bit rounding boundary by at
// most one code value; anything more is a real difference (the golden tolerance).
constexpr double kOneCodeValue = 1.0 / 255.0 + 1e-6;



class ViewerScreenshot : public ::testing::Test {
protected:
    void SetUp() override {
        if (!haveXvfb()) GTEST_SKIP() << "xvfb-run / Xvfb not installed (Debian package xvfb)";
        std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        for (char& c : name)
            if (c == '/') c = '_';  // parameterised tests are named "Test/N"
        dir = fs::temp_directory_path() / ("neumip_viewer_screenshot_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(dir);
        fs::create_directories(dir);
        TestMaterialOptions o;  // the default test material: 7 channels, offset module, 25-wide decoder
        saveMaterial(makeTestMaterial(o), dir / "test.neumip");
    }
    void TearDown() override {
        if (!HasFailure() && !dir.empty()) fs::remove_all(dir);
    }
    void writeScene(const nlohmann::json& shot) { std::ofstream(dir / "scene.json") << shot.dump(2); }

    fs::path dir;
};

}  // namespace

// Scenes that differ from the defaults in what reaches the shader: a point light, uv scale,
// exposure and a non-square window; and a directional light with an orthographic camera, which
// neumip-capture folds into its shader as constants while the viewer keeps them uniforms (so the
// light can move without a recompile): the images must still agree.
nlohmann::json pointLightScene() {
    return {{"material", "test.neumip"}, {"mesh", "plane"}, {"width", 240}, {"height", 160}, {"uv_scale", {2.0, 3.0}},
            {"exposure", 0.5}, {"camera", {{"position", {0.4, 1.6, 1.9}}, {"target", {0.1, 0.0, 0.0}}, {"fov_deg", 50}}},
            {"light", {{"type", "point"}, {"position", {-0.8, 1.5, 0.6}}, {"intensity", 2.5}}},
            {"output", "capture.png"}};
}

nlohmann::json directionalOrthographicScene() {
    return {{"material", "test.neumip"}, {"mesh", "plane"}, {"width", 200}, {"height", 200}, {"uv_scale", 1.5},
            {"camera", {{"type", "orthographic"}, {"position", {0.8, 2.0, 1.2}}, {"extent", 2.4}}},
            {"light", {{"type", "directional"}, {"direction", {0.3, 0.8, -0.4}}, {"intensity", 1.5}}},
            {"output", "capture.png"}};
}

class ViewerEqualsCapture : public ViewerScreenshot, public ::testing::WithParamInterface<int> {};

TEST_P(ViewerEqualsCapture, OfTheSameScene) {
    writeScene(GetParam() == 0 ? pointLightScene() : directionalOrthographicScene());
    const std::string view = NEUMIP_VIEW_EXE;
    ASSERT_EQ(run(underXvfb(view + " --scene " + (dir / "scene.json").string() + " --frames 3 --no-panel --no-vsync" +
                            " --screenshot " + (dir / "view.png").string() + " --window-screenshot " +
                            (dir / "window.png").string()),
                  dir / "view.log"),
              0)
        << readText(dir / "view.log");
    ASSERT_EQ(run(std::string(NEUMIP_CAPTURE_EXE) + " " + (dir / "scene.json").string(), dir / "capture.log"), 0)
        << readText(dir / "capture.log");

    const Image capture = readImage(dir / "capture.png");
    const Image screenshot = readImage(dir / "view.png");
    const Image window = readImage(dir / "window.png");
    for (const Image* image : {&screenshot, &window}) {
        ASSERT_EQ(image->width, capture.width);
        ASSERT_EQ(image->height, capture.height);
        const double d = maxAbsDifference(*image, capture);
        std::printf("%s vs capture: max difference %.0f code values\n", image == &screenshot ? "screenshot" : "window", d * 255.0);
        EXPECT_LE(d, kOneCodeValue);
    }
    // The image is not trivially equal (e.g. all black): the lit plane covers most pixels.
    double sum = 0;
    for (float v : capture.pixels) sum += v;
    EXPECT_GT(sum / double(capture.pixels.size()), 0.05);
    EXPECT_TRUE(neumip::testing::showsContent(capture));

    // The scene file saved with the screenshot reproduces it with neumip-capture.
    ASSERT_TRUE(fs::exists(dir / "view.json"));
    ASSERT_EQ(run(std::string(NEUMIP_CAPTURE_EXE) + " " + (dir / "view.json").string(), dir / "recapture.log"), 0)
        << readText(dir / "recapture.log");
    const Image recapture = readImage(dir / "view.capture.png");
    ASSERT_EQ(recapture.width, screenshot.width);
    EXPECT_LE(maxAbsDifference(recapture, screenshot), kOneCodeValue);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ViewerEqualsCapture, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& i) { return i.param == 0 ? "PointLight" : "DirectionalOrthographic"; });

TEST_F(ViewerScreenshot, PanelDrawsOverTheRenderOnly) {
    // With the panel shown the window differs from the render (the panel is there), but the
    // scripted render screenshot does not include it.
    writeScene({{"material", "test.neumip"}, {"mesh", "sphere"}, {"width", 480}, {"height", 360}, {"output", "capture.png"}});
    const std::string view = NEUMIP_VIEW_EXE;
    ASSERT_EQ(run(underXvfb(view + " --scene " + (dir / "scene.json").string() + " --frames 2 --no-vsync --screenshot " +
                            (dir / "view.png").string() + " --window-screenshot " + (dir / "window.png").string()),
                  dir / "view.log"),
              0)
        << readText(dir / "view.log");
    ASSERT_EQ(run(std::string(NEUMIP_CAPTURE_EXE) + " " + (dir / "scene.json").string(), dir / "capture.log"), 0);
    const Image capture = readImage(dir / "capture.png");
    EXPECT_LE(maxAbsDifference(readImage(dir / "view.png"), capture), kOneCodeValue);
    EXPECT_TRUE(neumip::testing::showsContent(capture)) << "two blank images would be equal as well";
    EXPECT_GT(maxAbsDifference(readImage(dir / "window.png"), capture), 0.25);
    // The viewer prints its timings: the first frame and the GL timer query medians.
    const std::string log = readText(dir / "view.log");
    EXPECT_NE(log.find("first frame"), std::string::npos) << log;
    EXPECT_NE(log.find("GL timer query"), std::string::npos) << log;
}

TEST(ViewerStartup, BadMaterialIsAClearError) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run / Xvfb not installed (Debian package xvfb)";
    const fs::path log = fs::temp_directory_path() / ("neumip_viewer_bad_" + std::to_string(::getpid()) + ".log");
    const std::string view = NEUMIP_VIEW_EXE;
    EXPECT_EQ(run(underXvfb(view + " --material /nonexistent/none.neumip --frames 1"), log), 1) << readText(log);
    EXPECT_NE(readText(log).find("none.neumip"), std::string::npos) << readText(log);
    fs::remove(log);
}
