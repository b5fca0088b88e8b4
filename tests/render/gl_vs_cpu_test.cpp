// GL rendering equals the plain C++ evaluation of M at sampled pixels (NEUMIP.md §7).
#include <cmath>
#include <filesystem>
#include <initializer_list>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "model/evaluate.h"
#include "model/frame.h"
#include "render/renderer.h"
#include "scene/footprint.h"

namespace neumip {
namespace {

using testing::loadedTestMaterial;
using testing::osmesaContext;

// Tolerances. Both sides read the same half-float texels and run the same formulas in float.
// llvmpipe filters float textures with float weights, so in texture space (flat shots: exact
// texel-centre uv, fixed level) only the order of float roundings differs: ~1e-7 relative per
// operation over four 25-term layers and the exp of the head, measured 4e-6 at most; 2e-5 leaves
// a factor of 5 and still fails on any real formula difference (a sign, a swapped input).
constexpr float kFlatTolerance = 2e-5f;
// On a mesh the rasterizer interpolates uv with float barycentrics (~1e-6 relative of |uv| ≈ 3
// periods, i.e. ~2e-4 level-0 texels at R = 64) and takes derivatives across its 2x2 quad, which
// the test reproduces from the exact plane geometry; with latent gradients up to ~0.5 per texel
// and a decoder gain ~3 that bounds the difference near 3e-4 (measured 1.9e-4).
constexpr float kMeshTolerance = 1e-3f;

glm::vec3 pixelRgb(const Image& image, int x, int row) {
    return {image.at(x, row, 0), image.at(x, row, 1), image.at(x, row, 2)};
}

// A flat shot of `m` (texture space, one pixel per level-0 texel) against the C++ evaluation at
// every third texel centre: the largest difference of any channel, and the brightest expected
// channel (a comparison of two black images proves nothing).
struct FlatComparison {
    float worst = 0.0f, brightest = 0.0f;
};
FlatComparison compareFlatShot(Renderer& renderer, const Material& m, glm::vec2 wiXy, glm::vec2 woXy, float level,
                               bool offset = true) {
    Shot shot;
    shot.mode = ShotMode::Flat;
    shot.wi = wiXy;
    shot.wo = woXy;
    shot.level = level;
    shot.offset = offset;
    renderer.draw(shot);
    const Image image = renderer.readback();
    EXPECT_EQ(image.width, m.pyramid.resolution);
    const glm::vec3 wi(wiXy, std::sqrt(1.0f - glm::dot(wiXy, wiXy))), wo(woXy, std::sqrt(1.0f - glm::dot(woXy, woXy)));
    FlatComparison c;
    for (int row = 0; row < image.height; row += 3)
        for (int x = 0; x < image.width; x += 3) {
            // Top-first row `row` is texel row height-1-row: v = 1 - (row + 0.5)/R.
            const glm::vec2 uv((x + 0.5f) / image.width, 1.0f - (row + 0.5f) / image.height);
            const glm::vec3 expected = evaluateAtLevel(m, uv, level, wi, wo, {.offset = offset});
            const glm::vec3 got = pixelRgb(image, x, row);
            for (int k = 0; k < 3; ++k) {
                c.worst = std::max(c.worst, std::abs(got[k] - expected[k]));
                c.brightest = std::max(c.brightest, expected[k]);
            }
        }
    return c;
}

struct FlatCase {
    glm::vec2 wi, wo;
    float level;
    bool offset = true;
};

// Each case's flat shot of `m` equals the C++ evaluation within kFlatTolerance; returns the
// brightest expected channel over the cases.
float expectFlatShotsMatch(const Material& m, std::initializer_list<FlatCase> cases) {
    Renderer renderer(osmesaContext());
    renderer.setMaterial(m);
    float brightest = 0.0f;
    for (const FlatCase& c : cases) {
        const FlatComparison r = compareFlatShot(renderer, m, c.wi, c.wo, c.level, c.offset);
        EXPECT_LT(r.worst, kFlatTolerance) << "level " << c.level << " wi " << c.wi.x << "," << c.wi.y << " wo "
                                           << c.wo.x << "," << c.wo.y << " offset " << c.offset;
        brightest = std::max(brightest, r.brightest);
    }
    return brightest;
}

TEST(GlVsCpu, FlatShotsMatchAtEveryLevelAndDirection) {
    expectFlatShotsMatch(loadedTestMaterial(), {
        {{0.3f, 0.2f}, {0.0f, 0.0f}, 0.0f, true},   {{-0.6f, 0.1f}, {0.4f, -0.3f}, 0.0f, true},
        {{0.0f, 0.0f}, {0.7f, 0.2f}, 2.0f, true},   {{0.2f, -0.5f}, {-0.5f, 0.5f}, 1.5f, true},
        {{0.2f, -0.5f}, {-0.5f, 0.5f}, 1.5f, false}, {{0.5f, 0.5f}, {0.1f, 0.1f}, 5.0f, true},
    });
}

TEST(GlVsCpu, DeclaredDecoderInputsAndFactoredCosineMatch) {
    // A version-2 layout: the half vector before ωi and ωo, the cosine factored out. Grazing
    // lights included, where the factor matters most.
    TestMaterialOptions o;
    o.decoderLayout.directions = {DirectionInput::Half, DirectionInput::Wi, DirectionInput::Wo};
    o.decoderLayout.cosineFactored = true;
    const float brightest = expectFlatShotsMatch(loadedTestMaterial(o, "layout"), {
        {{0.3f, 0.2f}, {0.0f, 0.0f}, 0.0f}, {{-0.6f, 0.1f}, {0.4f, -0.3f}, 1.5f}, {{0.99f, 0.0f}, {-0.2f, 0.5f}, 0.0f},
        {{0.0f, -0.9999f}, {0.3f, 0.3f}, 3.0f},
    });
    EXPECT_GT(brightest, 0.05f) << "the comparison needs lit pixels";
}

TEST(GlVsCpu, EightChannelsFillBothTexturesAndMatch) {
    // Eight latent channels (pyramid and offset texture): the second RGBA texture of each is full,
    // so its fourth component is a real input, not padding.
    TestMaterialOptions o;
    o.channels = 8;
    o.decoderLayout.directions = {DirectionInput::Wi, DirectionInput::Wo, DirectionInput::Half};
    o.decoderLayout.cosineFactored = true;
    const Material m = loadedTestMaterial(o, "eight");
    ASSERT_EQ(m.pyramid.channels, 8);
    ASSERT_EQ(m.offset->texture.channels, 8);
    const float brightest = expectFlatShotsMatch(m, {
        {{0.3f, 0.2f}, {0.0f, 0.0f}, 0.0f}, {{-0.6f, 0.1f}, {0.6f, -0.5f}, 1.5f}, {{0.5f, 0.5f}, {0.1f, 0.1f}, 4.0f}});
    EXPECT_GT(brightest, 0.05f) << "the comparison needs lit pixels";
}

TEST(GlVsCpu, OffsetStepsMatch) {
    // A version-3 offset of three fixed-point steps, at views from the normal down to 10°
    // elevation, where the later steps move the lookup most.
    TestMaterialOptions o;
    o.offsetSteps = 3;
    const Material m = loadedTestMaterial(o, "steps");
    ASSERT_EQ(m.offset->steps, 3);
    expectFlatShotsMatch(m, {
        {{0.3f, 0.2f}, {0.0f, 0.0f}, 0.0f}, {{-0.6f, 0.1f}, {0.6f, -0.5f}, 0.0f}, {{0.2f, 0.4f}, {-0.98f, 0.05f}, 1.5f},
        {{0.0f, -0.5f}, {0.3f, 0.9f}, 3.0f},
    });
}

TEST(GlVsCpu, OffsetMarchMatches) {
    // A version-6 offset march of 8 samples down to 0.2 periods, with light reads that follow its
    // depth: views from the normal to 10° elevation (the march's longest rays), a coarse level.
    TestMaterialOptions o;
    o.marchSamples = 8;
    o.marchDepth = 0.2f;
    o.decoderLayout.directions = {DirectionInput::Wi, DirectionInput::Wo, DirectionInput::Half};
    o.decoderLayout.cosineFactored = true;
    o.decoderLayout.lightRead = LightRead{{0.5f, 1.0f}, 0.2f};
    const Material m = loadedTestMaterial(o, "march");
    ASSERT_TRUE(m.offset->march);
    const float brightest = expectFlatShotsMatch(m, {
        {{0.3f, 0.2f}, {0.0f, 0.0f}, 0.0f}, {{-0.6f, 0.1f}, {0.6f, -0.5f}, 0.0f}, {{0.2f, 0.4f}, {-0.98f, 0.05f}, 1.5f},
        {{0.0f, -0.5f}, {0.3f, 0.9f}, 3.0f},
    });
    EXPECT_GT(brightest, 0.05f) << "the comparison needs lit pixels";
}

TEST(GlVsCpu, LightReadMatches) {
    // A decoder that also reads the pyramid three times on the shadow ray, after two offset steps:
    // grazing lights, where the reads land farthest from u' (and where max(ωi.z, 0.2) clamps),
    // the offset off (the reads land on u' itself), and a coarse level.
    TestMaterialOptions o;
    o.offsetSteps = 2;
    o.decoderLayout.directions = {DirectionInput::Wi, DirectionInput::Wo, DirectionInput::Half};
    o.decoderLayout.cosineFactored = true;
    o.decoderLayout.lightRead = LightRead{{0.25f, 0.5f, 1.0f}, 0.2f};
    const Material m = loadedTestMaterial(o, "light-read");
    ASSERT_TRUE(m.decoderLayout.lightRead);
    const float brightest = expectFlatShotsMatch(m, {
        {{0.3f, 0.2f}, {0.0f, 0.0f}, 0.0f}, {{-0.95f, 0.1f}, {0.4f, -0.3f}, 0.0f}, {{0.0f, 0.99f}, {-0.6f, 0.5f}, 1.5f},
        {{0.7f, -0.7f}, {0.3f, 0.3f}, 0.0f, false}, {{0.5f, 0.5f}, {0.1f, 0.1f}, 3.0f},
    });
    EXPECT_GT(brightest, 0.05f) << "the comparison needs lit pixels";
}

TEST(GlVsCpu, ShippedTrainedMaterialsMatchInTextureSpace) {
    namespace fs = std::filesystem;
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(NEUMIP_SOURCE_DIR) / "materials")) {
        if (entry.path().extension() != ".neumip") continue;
        SCOPED_TRACE(entry.path().filename().string());
        const Material m = loadMaterial(entry.path());
        Renderer renderer(osmesaContext());
        renderer.setMaterial(m);
        Shot shot;
        shot.mode = ShotMode::Flat;
        shot.wi = {-0.4f, 0.3f};
        shot.wo = {0.5f, -0.2f};
        shot.level = 1.5f;
        renderer.draw(shot);
        const Image image = renderer.readback();
        const glm::vec3 wi(shot.wi, std::sqrt(1.0f - glm::dot(shot.wi, shot.wi)));
        const glm::vec3 wo(shot.wo, std::sqrt(1.0f - glm::dot(shot.wo, shot.wo)));
        float worst = 0.0f;
        for (int row = 0; row < image.height; row += 5)
            for (int x = 0; x < image.width; x += 5) {
                const glm::vec2 uv((x + 0.5f) / image.width, 1.0f - (row + 0.5f) / image.height);
                const glm::vec3 expected = evaluateAtLevel(m, uv, shot.level, wi, wo);
                const glm::vec3 got = pixelRgb(image, x, row);
                // Trained radiance reaches ~20 (specular highlights): compare relative to 1 or the value.
                for (int k = 0; k < 3; ++k)
                    worst = std::max(worst, std::abs(got[k] - expected[k]) / std::max(1.0f, std::abs(expected[k])));
            }
        EXPECT_LT(worst, kFlatTolerance);
        ++checked;
    }
    EXPECT_GE(checked, 5) << "the five shipped materials";
}

// Ray through the centre of GL pixel (x, y) (y counted from the bottom) onto the plane y = 0.
glm::vec3 planeHit(const Shot& shot, float x, float y) {
    const glm::mat4 inverse =
        glm::inverse(shot.camera.projection(float(shot.width) / float(shot.height)) * shot.camera.view());
    const glm::vec2 ndc(2.0f * x / float(shot.width) - 1.0f, 2.0f * y / float(shot.height) - 1.0f);
    glm::vec4 nearPoint = inverse * glm::vec4(ndc, -1.0f, 1.0f), farPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 a = glm::vec3(nearPoint) / nearPoint.w, b = glm::vec3(farPoint) / farPoint.w;
    const float t = a.y / (a.y - b.y);
    return a + t * (b - a);
}

glm::vec2 planeUv(const Shot& shot, glm::vec3 p) { return glm::vec2((p.x + 1.0f) * 0.5f, (1.0f - p.z) * 0.5f) * shot.uvScale; }

TEST(GlVsCpu, PlaneViewMatchesWithDirectionsAndFootprintFromTheCamera) {
    const Material m = loadedTestMaterial();
    Renderer renderer(osmesaContext());
    renderer.setMaterial(m);
    Shot shot;
    shot.width = shot.height = 128;
    shot.uvScale = glm::vec2(3.0f);
    shot.camera.position = {0.4f, 1.6f, 2.2f};
    shot.camera.fovDeg = 40.0f;
    shot.light.type = Light::Type::Point;
    shot.light.position = {-1.0f, 1.5f, 0.5f};
    shot.light.intensity = 2.0f;
    renderer.draw(shot);
    const Image image = renderer.readback();
    int compared = 0;
    float worst = 0.0f;
    const Frame frame{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
    for (int y = 0; y + 1 < shot.height; y += 6)  // even pixels: each the corner of its 2x2 quad
        for (int x = 0; x + 1 < shot.width; x += 6) {
            if (image.at(x, shot.height - 1 - y, 3) != 1.0f) continue;  // off the plane
            const glm::vec3 p = planeHit(shot, x + 0.5f, y + 0.5f);
            if (std::abs(p.x) > 0.98f || std::abs(p.z) > 0.98f) continue;
            // GL's derivatives are differences across the pixel's 2x2 quad.
            const glm::vec2 uv = planeUv(shot, p);
            const glm::vec2 dx = planeUv(shot, planeHit(shot, x + 1.5f, y + 0.5f)) - uv;
            const glm::vec2 dy = planeUv(shot, planeHit(shot, x + 0.5f, y + 1.5f)) - uv;
            const float rho = std::max(glm::length(dx), glm::length(dy)) * float(m.pyramid.resolution);
            const glm::vec3 toLight = shot.light.position - p;
            Query q;
            q.uv = uv;
            q.sigma = kPixelFilterSigma * rho;
            q.wi = frame.toLocal(glm::normalize(toLight));
            q.wo = frame.toLocal(glm::normalize(shot.camera.position - p));
            const glm::vec3 expected = evaluate(m, q) * shot.light.intensity / glm::dot(toLight, toLight);
            const glm::vec3 got = pixelRgb(image, x, shot.height - 1 - y);
            for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(got[k] - expected[k]));
            ++compared;
        }
    EXPECT_GT(compared, 100);
    EXPECT_LT(worst, kMeshTolerance);
}

}  // namespace
}  // namespace neumip
