// Numerical stability on stiff and extreme inputs (the GL path and the C++ evaluation alike):
// every pixel stays finite, never negative, and below the documented bound
//   radiance <= (e^kMaxLogRadiance - 1) · 1.1 · irradiance
// (the largest value boundedExp and the shadow factor 0.1 + sigmoid < 1.1 allow).
// Runs on the synthetic test material, a copy with decoder weights scaled until exp would
// overflow, and every shipped material in materials/.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "../render/gl_fixture.h"
#include "../render/image_checks.h"
#include "model/evaluate.h"
#include "model/frame.h"
#include "model/guards.h"
#include "render/renderer.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;

const float kMaxRadiancePerIrradiance = (std::exp(layout::kMaxLogRadiance) - 1.0f) * 1.1f;
// GLSL only promises exp to within 3 + 2|x| ulp (GLSL 4.50 §4.7.1): 43 ulp ≈ 2.6e-6 relative
// at x = 20, so GL pixels sitting on the bound may exceed the C++ value by that much.
constexpr float kGlExpSlack = 1.0f + 1e-5f;

struct Case {
    std::string name;
    fs::path folder;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }  // readable test names in ctest

std::vector<Case> materials() {
    std::vector<Case> cases;
    // The synthetic material, and the same with the last decoder layer ×1e4: A·y then reaches
    // thousands, far past where a plain exp overflows float (88.7).
    Material overflow = makeTestMaterial({.resolution = 32, .levels = 5});
    for (float& w : overflow.decoder.layers.back().weight) w *= 1e4f;
    for (float& b : overflow.decoder.layers.back().bias) b = b * 1e4f + 200.0f;
    // scratchDir is per process: every test process writes these materials when it starts.
    const fs::path dir = testing::scratchDir("stability");
    saveMaterial(makeTestMaterial({.resolution = 32, .levels = 5}), dir / "test.neumip");
    saveMaterial(overflow, dir / "overflow.neumip");
    cases.push_back({"test", dir / "test.neumip"});
    cases.push_back({"overflow", dir / "overflow.neumip"});
    const fs::path shipped = fs::path(NEUMIP_SOURCE_DIR) / "materials";
    if (fs::is_directory(shipped))
        for (const auto& entry : fs::directory_iterator(shipped))
            if (entry.path().extension() == ".neumip") cases.push_back({entry.path().stem().string(), entry.path()});
    return cases;
}

// What a render must show besides staying bounded: a lit, non-constant image where the light and
// the camera see the surface, anything (black included) where they may not.
enum class Content { Shown, MayBeBlack };

void expectBounded(const Image& image, float irradiance, const std::string& what, Content content = Content::Shown) {
    if (content == Content::Shown) EXPECT_TRUE(testing::showsContent(image)) << what;
    size_t bad = 0;
    float worst = 0.0f;
    for (size_t p = 0; p < size_t(image.width) * image.height; ++p)
        for (int c = 0; c < 3; ++c) {
            const float v = image.pixels[p * image.channels + c];
            if (!std::isfinite(v) || v < 0.0f || v > kMaxRadiancePerIrradiance * kGlExpSlack * irradiance) ++bad;
            if (std::isfinite(v)) worst = std::max(worst, v);
        }
    EXPECT_EQ(bad, 0u) << what << ": " << bad << " channels non-finite, negative or above the bound (max " << worst << ")";
}

class Stability : public ::testing::TestWithParam<Case> {
protected:
    void SetUp() override {
        material = loadMaterial(GetParam().folder);
        renderer = std::make_unique<Renderer>(testing::osmesaContext());
        renderer->setMaterial(material);
    }
    Image render(const Shot& shot) {
        renderer->draw(shot);
        return renderer->readback();
    }
    Material material;
    std::unique_ptr<Renderer> renderer;
};

Shot planeShot() {
    Shot s;
    s.width = s.height = 64;
    s.camera.position = {0.0f, 1.5f, 1.5f};
    s.light.direction = {0.3f, 1.0f, 0.2f};
    return s;
}

TEST_P(Stability, CpuEvaluationAtGrazingBelowHorizonAndNonFiniteInputs) {
    const float zs[] = {1.0f, 0.5f, 1e-3f, 0.0f, -1e-3f, -0.5f};
    const float nan = std::nanf(""), inf = INFINITY;
    for (float zi : zs)
        for (float zo : zs) {
            const auto dir = [](float z, float phi) {
                const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
                return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
            };
            for (float sigma : {1e-6f, 0.5f, 3.0f, 1e6f, inf}) {
                const glm::vec3 rgb = evaluate(material, {{0.37f, -2.2f}, sigma, dir(zi, 0.3f), dir(zo, 2.0f)});
                for (int k = 0; k < 3; ++k) {
                    ASSERT_TRUE(std::isfinite(rgb[k])) << zi << " " << zo << " " << sigma;
                    ASSERT_GE(rgb[k], 0.0f);
                    ASSERT_LE(rgb[k], kMaxRadiancePerIrradiance);
                    if (zi <= 0.0f || zo <= 0.0f) ASSERT_EQ(rgb[k], 0.0f) << "faces away: M = 0";
                }
            }
        }
    for (const Query& q : {Query{{nan, 0.0f}, 0.5f, {0, 0, 1}, {0, 0, 1}}, Query{{0.0f, inf}, 0.5f, {0, 0, 1}, {0, 0, 1}},
                           Query{{0.0f, 0.0f}, nan, {0, 0, 1}, {0, 0, 1}}, Query{{0.0f, 0.0f}, 0.5f, {nan, 0, nan}, {0, 0, 1}},
                           Query{{0.0f, 0.0f}, 0.5f, {0, 0, 1}, {inf, 0, 1}}, Query{{1e4f + 0.3f, -1e4f}, 0.5f, {0, 0, 1}, {0.5f, 0, 0.8f}}}) {
        const glm::vec3 rgb = evaluate(material, q);
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(rgb[k]) && rgb[k] >= 0.0f);
    }
}

TEST_P(Stability, GrazingViewsAndLightsOnThePlane) {
    for (float height : {1e-3f, 0.05f, 0.5f}) {
        for (glm::vec3 light : {glm::vec3(0, 1e-3f, 1), glm::vec3(0, 0, 1), glm::vec3(1, -0.2f, 0), glm::vec3(0.2f, 1, 0)}) {
            Shot s = planeShot();
            s.camera.position = {0.0f, height, 2.5f};
            s.camera.target = {0.0f, 0.0f, 0.0f};
            s.light.direction = light;
            // Below or on the horizon the surface is black; the lowest camera sees the plane edge-on.
            const bool seen = light.y >= 0.2f && height >= 0.05f;
            expectBounded(render(s), 1.0f, "camera height " + std::to_string(height), seen ? Content::Shown : Content::MayBeBlack);
        }
    }
}

TEST_P(Stability, FootprintsFromMagnificationToBeyondTheCoarsestLevel) {
    for (float scale : {1e-3f, 0.1f, 1.0f, 16.0f, 1e3f, 1e5f}) {
        Shot s = planeShot();
        s.uvScale = glm::vec2(scale);
        expectBounded(render(s), 1.0f, "uv_scale " + std::to_string(scale));
        s.view = ShotView::Level;
        const Image level = render(s);
        for (size_t p = 0; p < size_t(level.width) * level.height; ++p)
            ASSERT_TRUE(std::isfinite(level.pixels[p * 4]) && std::isfinite(level.pixels[p * 4 + 2]));
    }
}

TEST_P(Stability, LargeUvOffsetsKeepFullPrecision) {
    Shot near = planeShot(), far = planeShot();
    near.uvOffset = {0.25, 0.5};
    far.uvOffset = {1e4 + 0.25, -1e4 + 0.5};
    const Image a = render(near), b = render(far);
    EXPECT_EQ(a.pixels, b.pixels) << "a shift by whole periods must not change the image";
    EXPECT_TRUE(testing::showsContent(a)) << "two blank images would be equal as well";
    expectBounded(b, 1.0f, "uv_offset 1e4");
}

TEST_P(Stability, SpherePolesAndSeam) {
    for (glm::vec3 eye : {glm::vec3(0, 3, 0.001f), glm::vec3(0, -3, 0.001f), glm::vec3(0, 0, 3), glm::vec3(0.001f, 3, 0)}) {
        Shot s;
        s.mesh = "sphere";
        s.width = s.height = 96;
        s.uvScale = {4.0f, 2.0f};
        s.camera.position = eye;
        s.camera.up = std::abs(eye.y) > 1.0f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        s.light.type = Light::Type::Point;
        s.light.position = eye * 1.2f + glm::vec3(0.5f, 0.3f, 0.0f);
        s.light.intensity = 9.0f;
        const float irradianceAtSurface = s.light.intensity / std::pow(glm::length(s.light.position) - 1.0f, 2.0f);
        expectBounded(render(s), irradianceAtSurface, "sphere seen from " + std::to_string(eye.x) + "," + std::to_string(eye.y));
        if (eye != glm::vec3(0, 0, 3)) continue;
        // The seam (u = 0 at +z) runs down the middle of this view. Derivatives of uv are taken
        // inside each triangle, never across the seam, so in the smooth centre of the disc the
        // level must not jump by a whole level between neighbouring pixels (a seam spike would
        // reach the coarsest level).
        s.view = ShotView::Level;
        const Image image = render(s);
        const float levels = float(material.pyramid.levelCount() - 1);
        auto level = [&](int x, int y) {  // inverse of falseColor() in glsl/neumip.frag
            const float r = image.at(x, y, 0), b = image.at(x, y, 2);
            return levels * (r > 0.0f ? 0.5f * (1.0f + r) : 0.5f * (1.0f - b));
        };
        for (int y = s.height / 4; y < 3 * s.height / 4; ++y)
            for (int x = s.width / 4; x < 3 * s.width / 4; ++x)
                ASSERT_LT(std::abs(level(x, y) - level(x + 1, y)), 1.0f)
                    << "level jumps between pixels " << x << " and " << x + 1 << " of row " << y;
    }
}

TEST_P(Stability, BrightLightsStayFinite) {
    Shot s = planeShot();
    s.light.type = Light::Type::Point;
    s.light.position = {0.0f, 0.2f, 0.0f};
    s.light.intensity = 1e4f;
    expectBounded(render(s), 1e4f / (0.2f * 0.2f), "point light of intensity 1e4 at 0.2");
}

TEST_P(Stability, ZeroSizeViewportDrawsNothing) {
    Shot s = planeShot();
    s.width = 0;
    EXPECT_EQ(renderer->draw(s), 0.0);
    EXPECT_EQ(renderer->readback().pixels.size(), 0u);
    s.width = 64;
    s.height = 0;
    EXPECT_EQ(renderer->draw(s), 0.0);
    EXPECT_EQ(renderer->api().GetError(), GLenum(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Materials, Stability, ::testing::ValuesIn(materials()),
                         [](const auto& info) { return info.param.name; });

TEST(Guards, TangentFrameIsOrthonormalEvenForDegenerateTangents) {
    for (glm::vec3 t : {glm::vec3(0, 1, 0), glm::vec3(0), glm::vec3(0, 1e-20f, 0), glm::vec3(1, 0, 0)}) {
        const Frame f = tangentFrame({0, 1, 0}, t);
        EXPECT_NEAR(glm::length(f.x), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::length(f.y), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(f.x, f.z), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::cross(f.x, f.y), f.z), 1.0f, 1e-6f) << "right-handed";
    }
}

TEST(Guards, BoundedExpAndOffsetCosine) {
    EXPECT_TRUE(std::isfinite(boundedExp(1e30f)));
    EXPECT_EQ(boundedExp(1e30f), std::exp(layout::kMaxLogRadiance));
    EXPECT_EQ(boundedExp(1.0f), std::exp(1.0f));
    EXPECT_EQ(offsetCosine(0.0f, 0.6f), 0.6f);
    EXPECT_EQ(offsetCosine(0.9f, 0.6f), 0.9f);
    EXPECT_EQ(finiteOrZero(glm::vec3(NAN, INFINITY, 2.0f)), glm::vec3(0.0f, 0.0f, 2.0f));
}

}  // namespace
}  // namespace neumip
