// How the renderer draws a mesh must not change its picture. The plane is shaded forward, in one
// pass over the mesh (render/shader_source.h, shadesForward); every other mesh in two, a surface
// pass into float targets and a full-screen material pass. The sphere's back faces are culled
// when no view ray can reach them (Renderer::backFacesHidden; the goldens hold the case where
// they are hidden, unchanged to the bit).
// Both compute the same surface point with the same operations (glsl/surface_point.glsl) and
// the forward pass rebuilds ωi.z and ωo.z from xy like the two-pass one, so the images must be
// the same bits, not merely close: any difference is a bug in one of the paths.
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "image_checks.h"
#include "render/renderer.h"
#include "material/test_material.h"
#include "scene/scene.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;

::testing::AssertionResult sameBits(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        return ::testing::AssertionFailure() << "the images differ in size";
    for (size_t k = 0; k < a.pixels.size(); ++k)
        if (std::memcmp(&a.pixels[k], &b.pixels[k], sizeof(float)) != 0)
            return ::testing::AssertionFailure() << "value " << k << " (pixel " << k / size_t(a.channels) << "): " << a.pixels[k]
                                                 << " forward, " << b.pixels[k] << " in two passes";
    return ::testing::AssertionSuccess();
}

// The golden scene's plane shots and variations of what the passes compute differently: the
// light and camera types (folded to constants or not), the offset module, the views.
std::vector<Shot> planeShots() {
    std::vector<Shot> shots;
    for (const Shot& golden : loadScene(fs::path(NEUMIP_SOURCE_DIR) / "tests/goldens/goldens.json")) {
        if (golden.mode == ShotMode::Flat || golden.mesh != "plane") continue;
        shots.push_back(golden);
        Shot s = golden;
        s.name += ", directional light, orthographic camera";
        s.light.type = Light::Type::Directional;
        s.light.direction = glm::normalize(glm::vec3(0.3f, 0.8f, -0.2f));
        s.camera.type = Camera::Type::Orthographic;
        shots.push_back(s);
        s = golden;
        s.name += ", no offset";
        s.offset = false;
        shots.push_back(s);
        for (ShotView view : {ShotView::Level, ShotView::Offset, ShotView::Latent}) {
            s = golden;
            s.name += fmt::format(", view {}", int(view));
            s.view = view;
            shots.push_back(s);
        }
    }
    return shots;
}

TEST(ForwardPass, PlaneImagesEqualTheTwoPassImagesBitForBit) {
    const std::vector<Shot> shots = planeShots();
    ASSERT_GE(shots.size(), 6u);
    const Material m = loadMaterial(shots.front().material);
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(m);
    for (const Shot& shot : shots)
        for (ShaderOptions options : {ShaderOptions{}, ShaderOptions{.foldSceneConstants = true}, ShaderOptions{.specialise = false}}) {
            SCOPED_TRACE(fmt::format("{} (specialise {}, fold {})", shot.name, options.specialise, options.foldSceneConstants));
            ASSERT_TRUE(shadesForward(shot, options));
            renderer.draw(shot, options);
            const Image forward = renderer.readback();
            options.forwardPlane = false;
            ASSERT_FALSE(shadesForward(shot, options));
            renderer.draw(shot, options);
            const Image twoPasses = renderer.readback();
            EXPECT_TRUE(testing::showsContent(forward));  // two black images would be equal too
            EXPECT_TRUE(sameBits(forward, twoPasses));
        }
}

TEST(ForwardPass, OnlyThePlaneIsShadedForward) {
    Shot shot;
    shot.mesh = "plane";
    EXPECT_TRUE(shadesForward(shot, {}));
    EXPECT_FALSE(shadesForward(shot, {.forwardPlane = false}));
    shot.mesh = "sphere";  // small triangles: two passes shade each pixel once
    EXPECT_FALSE(shadesForward(shot, {}));
    shot.mesh = "plane";
    shot.mode = ShotMode::Flat;
    EXPECT_FALSE(shadesForward(shot, {}));
}

// From inside the sphere every view ray meets a back face: none may be culled, so every pixel is
// covered (alpha 1; culled faces would leave the background, alpha 0).
TEST(BackFaceCulling, NotFromInsideTheSphere) {
    const Material m = makeTestMaterial({.resolution = 32, .levels = 4});
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(m);
    Shot shot;
    shot.mesh = "sphere";
    shot.width = shot.height = 32;
    shot.camera.position = {0.0f, 0.0f, -0.3f};
    shot.camera.target = {0.0f, 0.0f, 1.0f};
    renderer.draw(shot);
    const Image image = renderer.readback();
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) ASSERT_EQ(image.at(x, y, 3), 1.0f) << "pixel " << x << ", " << y;
}

// A frame drawn band by band (the viewer's full-size refine, docs/viewer.md) after an image of
// another size must equal one whole draw to the bit: the scissor only selects which fragments
// run, not what they compute. One plane (forward) and one sphere (two passes) shot.
TEST(BandedDraw, BandsEqualOneWholeDrawBitForBit) {
    const Material m = makeTestMaterial({.resolution = 32, .levels = 4});
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(m);
    for (const char* mesh : {"plane", "sphere"}) {
        SCOPED_TRACE(mesh);
        Shot shot;
        shot.mesh = mesh;
        shot.width = 96, shot.height = 64;
        renderer.draw(shot);
        const Image whole = renderer.readback();
        Shot reduced = shot;
        reduced.width = 32, reduced.height = 21;
        renderer.draw(reduced);
        for (const ImageRows rows : {ImageRows{0, 20}, ImageRows{20, 45}, ImageRows{45, 64}}) renderer.draw(shot, {}, rows);
        EXPECT_TRUE(testing::showsContent(whole));
        EXPECT_TRUE(sameBits(renderer.readback(), whole));
        // A band draws its rows only: the others keep the image before it.
        Shot relit = shot;
        relit.light.intensity *= 2.5f;
        renderer.draw(relit);
        const Image other = renderer.readback();
        ASSERT_FALSE(sameBits(other, whole));
        renderer.draw(shot);
        renderer.draw(relit, {}, ImageRows{20, 45});
        Image mixed = renderer.readback();
        int differing = 0;
        for (int y = 0; y < mixed.height; ++y)
            for (int x = 0; x < mixed.width; ++x)
                for (int c = 0; c < 4; ++c) {
                    const float want = (y >= 20 && y < 45 ? other : whole).at(x, y, c);
                    ASSERT_EQ(std::memcmp(&mixed.at(x, y, c), &want, sizeof(float)), 0) << "pixel " << x << ", " << y;
                    differing += whole.at(x, y, c) != other.at(x, y, c);
                }
        EXPECT_GT(differing, 100) << "the relit image should differ";
        // A band of a new size that does not start at the top row has nothing to stand on.
        renderer.draw(reduced);
        EXPECT_THROW(renderer.draw(shot, {}, ImageRows{20, 45}), std::logic_error);
    }
}

// What present() shows while a banded frame is unfinished: the image before it under the rows
// not drawn yet, also when the band sequence restarts before its end (the target's lower rows
// then hold neither image).
TEST(BandedDraw, PresentShowsTheImageBeforeUnderTheRowsNotDrawnYet) {
    const Material m = makeTestMaterial({.resolution = 32, .levels = 4});
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(m);
    const gl::Api& gl = renderer.api();
    constexpr int kWidth = 96, kHeight = 64;
    gl::Texture2D window(gl);
    window.allocate(GL_RGBA32F, kWidth, kHeight, 1);
    gl::Framebuffer framebuffer(gl);
    framebuffer.attachColor(window);
    framebuffer.requireComplete();
    auto presented = [&] {  // GL rows, bottom up
        renderer.present(framebuffer.id(), kWidth, kHeight, 0.0f);
        std::vector<float> rgba(size_t(kWidth) * kHeight * 4);
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
        gl.ReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_FLOAT, rgba.data());
        return rgba;
    };
    Shot shot;
    shot.mesh = "plane";
    shot.width = kWidth, shot.height = kHeight;
    Shot reduced = shot;
    reduced.width = 32, reduced.height = 21;
    renderer.draw(reduced);
    const std::vector<float> before = presented();
    Shot relit = shot;
    relit.light.intensity *= 2.5f;
    renderer.draw(shot, {}, ImageRows{0, 20});
    renderer.draw(shot, {}, ImageRows{20, 40});
    renderer.draw(relit, {}, ImageRows{0, 20});  // restarted: rows 20-40 hold the first sequence's band
    const std::vector<float> shown = presented();
    const size_t row = size_t(kWidth) * 4;
    for (int y = 0; y < kHeight - 20; ++y)  // window rows under the band drawn: the image before
        ASSERT_EQ(std::memcmp(&shown[y * row], &before[y * row], row * sizeof(float)), 0) << "GL row " << y;
    EXPECT_NE(std::memcmp(&shown[(kHeight - 20) * row], &before[(kHeight - 20) * row], 20 * row * sizeof(float)), 0)
        << "the top 20 rows are the relit band's";
}

}  // namespace
}  // namespace neumip
