// The classic baseline's shader (glsl/classic.frag) on hand-made maps whose right answer is
// known: Lambert on a flat top, the parallax shift onto a floor, a wall hiding the floor behind
// it and the shadow a ridge casts.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "image_checks.h"
#include "material/classic_material.h"
#include "render/renderer.h"

namespace neumip {
namespace {

struct Texel {
    glm::vec3 albedo{0.5f};
    float height = 1.0f;
    float specular = 0.0f;
};

ClassicMaterial makeMaps(int resolution, float depth, const std::function<Texel(int i, int j)>& texel) {
    Texture level0{resolution, kClassicChannels, std::vector<float>(size_t(resolution) * resolution * kClassicChannels, 0.0f)};
    for (int j = 0; j < resolution; ++j)
        for (int i = 0; i < resolution; ++i) {
            const Texel t = texel(i, j);
            for (int c = 0; c < 3; ++c) level0.at(i, j, kClassicAlbedo + c) = t.albedo[c];
            level0.at(i, j, kClassicHeight) = t.height;
            level0.at(i, j, kClassicNormal + 2) = 1.0f;
            level0.at(i, j, kClassicSpecular) = t.specular;
            for (int c = 0; c < 3; ++c) level0.at(i, j, kClassicF0 + c) = 0.04f;
            level0.at(i, j, kClassicRoughness) = 0.5f;
        }
    ClassicMaterial m;
    m.name = "test maps";
    m.depth = depth;
    m.maps = buildMipChain(level0, int(std::log2(resolution)) + 1);
    return m;
}

Shot flatShot(glm::vec2 wi, glm::vec2 wo) {
    Shot s;
    s.mode = ShotMode::Flat;
    s.wi = wi;
    s.wo = wo;
    s.level = 0.0f;
    return s;
}

// Pixel (i, j) of a flat render: uv = ((i + 0.5) / R, (j + 0.5) / R); images are top row first.
glm::vec3 pixel(const Image& image, int i, int j) {
    const float* p = &image.pixels[(size_t(image.height - 1 - j) * image.width + i) * 4];
    return {p[0], p[1], p[2]};
}

Image render(const ClassicMaterial& m, const Shot& shot, ShaderOptions options = {}) {
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(m);
    renderer.draw(shot, options);
    return renderer.readback();
}

TEST(Classic, FlatTopIsAlbedoTimesTheCosine) {
    const glm::vec3 albedo(0.8f, 0.5f, 0.2f);
    const ClassicMaterial m = makeMaps(16, 0.1f, [&](int, int) { return Texel{albedo, 1.0f}; });
    const glm::vec2 wi(0.3f, 0.4f);
    const Image image = render(m, flatShot(wi, {-0.2f, 0.1f}));
    // M is ρ cosθi: π times the radiance per unit irradiance (docs/conventions.md, "Radiance unit").
    const glm::vec3 expected = albedo * std::sqrt(1.0f - glm::dot(wi, wi));
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(pixel(image, i, j)[c], expected[c], 1e-6f) << i << " " << j;
}

TEST(Classic, ParallaxShiftsTheFloorByDepthTimesTangent) {
    // Everything at the floor z = -H: the view ray meets it H tanθ further along -ωo.xy.
    // H = 1/8 and tanθ = 1/2 make a shift of 1/16 period, 4 texels of 64.
    const int R = 64;
    auto albedo = [](int i, int j) { return glm::vec3((i % 16) / 16.0f, (j % 8) / 8.0f, ((i + j) % 5) / 5.0f); };
    const ClassicMaterial m = makeMaps(R, 0.125f, [&](int i, int j) { return Texel{albedo(i, j), 0.0f}; });
    const glm::vec2 wo(1.0f / std::sqrt(5.0f), 0.0f);  // tanθ = 1/2 toward +u
    const Image image = render(m, flatShot({0.0f, 0.0f}, wo));
    for (int j = 0; j < R; ++j)
        for (int i = 0; i < R; ++i) {
            const glm::vec3 expected = albedo((i - 4 + R) % R, j);
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(pixel(image, i, j)[c], expected[c], 1e-5f) << i << " " << j;
        }
}

TEST(Classic, ARaisedBandHidesTheFloorBehindIt) {
    // A white band on top (h = 1) over texels 32..47 of 64, a dark floor elsewhere. Seen from +u at
    // tanθ = 1/2 the floor appears shifted by 4 texels, except where the band is in the way: rays
    // entering over the band stop on its top (pixels 32..35 would otherwise show floor texels
    // 28..31), rays entering just past it (48..51) stop on its wall instead of the floor under it.
    const int R = 64;
    const ClassicMaterial m = makeMaps(R, 0.125f, [](int i, int) {
        return i >= 32 && i < 48 ? Texel{glm::vec3(1.0f), 1.0f} : Texel{glm::vec3(0.1f), 0.0f};
    });
    const Image image = render(m, flatShot({0.0f, 0.0f}, {1.0f / std::sqrt(5.0f), 0.0f}));
    const float band = 1.0f, floor = 0.1f;
    for (int i : {32, 33, 34, 35, 40, 47}) EXPECT_NEAR(pixel(image, i, 10).r, band, 1e-6f) << i;  // the top, unshifted
    // The wall's colour is the bilinear mix of the band's edge texels where the ray meets it (a
    // slope between texel centres 47 and 48, lower down the further out): part white, so at least
    // twice the floor's value.
    for (int i : {48, 49, 50, 51}) EXPECT_GT(pixel(image, i, 10).r, 2.0f * floor) << i;
    for (int i : {20, 26, 56, 60}) EXPECT_NEAR(pixel(image, i, 10).r, floor, 1e-6f) << i;  // open floor
}

TEST(Classic, ARidgeShadowsTheFloorOnTheSideAwayFromTheLight) {
    // A ridge (h = 1) over texels 32..35 of 64, H = 1/8, light from -u at tanθ = 4/3: its shadow
    // on the floor reaches H 4/3 = 1/6 period (10.7 texels) past the ridge, toward +u.
    const int R = 64;
    const ClassicMaterial m = makeMaps(R, 0.125f, [](int i, int) {
        return i >= 32 && i < 36 ? Texel{glm::vec3(0.5f), 1.0f} : Texel{glm::vec3(0.5f), 0.0f};
    });
    const glm::vec2 wi(-0.8f, 0.0f);
    Shot shot = flatShot(wi, {0.0f, 0.0f});
    const float lit = 0.5f * 0.6f;
    const Image shadowed = render(m, shot);
    for (int i : {37, 40, 44}) EXPECT_EQ(pixel(shadowed, i, 5).r, 0.0f) << i;
    for (int i : {20, 30, 50, 60}) EXPECT_NEAR(pixel(shadowed, i, 5).r, lit, 1e-6f) << i;
    shot.shadow = false;  // the switch leaves the shadow ray out
    const Image unshadowed = render(m, shot);
    for (int i : {37, 40, 44}) EXPECT_NEAR(pixel(unshadowed, i, 5).r, lit, 1e-6f) << i;
}

TEST(Classic, GrazingAndHorizonDirectionsStayFiniteAndBounded) {
    // ωo.z = 0 would send the march to infinity; parallaxCosine holds it at 0.05. Every pixel
    // must stay finite, non-negative and at most what the brightest BRDF lobe here can give.
    const ClassicMaterial m = makeMaps(32, 0.2f, [](int i, int j) {
        return Texel{glm::vec3(0.9f), 0.5f + 0.5f * std::cos(0.7f * i) * std::sin(0.5f * j), 0.5f};
    });
    for (glm::vec2 wo : {glm::vec2(1.0f, 0.0f), glm::vec2(0.0f, -0.9995f), glm::vec2(0.7071f, 0.7071f)})
        for (glm::vec2 wi : {glm::vec2(-1.0f, 0.0f), glm::vec2(0.0f, 0.0f), glm::vec2(0.5f, 0.8660f)}) {
            const Image image = render(m, flatShot(wi, wo));
            for (float v : image.pixels) {
                ASSERT_TRUE(std::isfinite(v)) << wi.x << " " << wo.x;
                ASSERT_GE(v, 0.0f);
                ASSERT_LE(v, 50.0f);  // GGX α 0.5 with π f cosθ stays far below this
            }
        }
}

TEST(Classic, GeneralAndSpecialisedShadersGiveTheSameImage) {
    const ClassicMaterial m = makeMaps(32, 0.1f, [](int i, int j) {
        return Texel{glm::vec3(0.2f + 0.02f * (i % 7)), 0.5f + 0.5f * std::sin(0.4f * i + 0.3f * j), 0.3f};
    });
    Shot shot;  // a mesh shot: the default plane and perspective camera, an oblique light
    shot.width = shot.height = 64;
    shot.light.direction = glm::normalize(glm::vec3(0.5f, 0.7f, 0.2f));
    for (bool shadow : {true, false}) {
        shot.shadow = shadow;
        const Image general = render(m, shot, {.specialise = false});
        const Image specialised = render(m, shot, {.specialise = true, .foldSceneConstants = true});
        ASSERT_EQ(general.pixels.size(), specialised.pixels.size());
        float worst = 0.0f;
        for (size_t k = 0; k < general.pixels.size(); ++k) worst = std::max(worst, std::abs(general.pixels[k] - specialised.pixels[k]));
        // Two black or two flat images would be equal as well.
        EXPECT_TRUE(testing::showsContent(general));
        EXPECT_TRUE(testing::showsContent(specialised));
        // Folding the plane's frame and the light reorders float operations; a march step that
        // flips on a last-bit difference would show as a much larger change than this.
        EXPECT_LT(worst, 1e-4f);
    }
}

}  // namespace
}  // namespace neumip
