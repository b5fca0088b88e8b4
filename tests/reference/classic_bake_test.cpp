// The classic baseline against the reference renderer's own definitions: the baked height map
// is the source's heightfield, and the shader's BRDF (glsl/brdf.glsl) is reference/brdf.cpp's.
#include <cmath>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "reference/brdf.h"
#include "classic/classic_bake.h"
#include "reference/procedural_heightfields.h"
#include "render/renderer.h"

namespace neumip::reference {
namespace {

TEST(ClassicBake, OneRayPerTexelCentreReadsTheHeightfieldAtItsVertices) {
    // Heightfield meshes put a vertex at every texel centre; a vertical ray there hits it.
    const int n = 32;
    const MaterialSource source = parseSource({{"kind", "cliff"}, {"resolution", n}, {"seed", 3}}, ".", "test cliff");
    const ProceduralHeightfield cliff = makeCliff(n, 3);
    const ClassicMaterial m = bakeClassic(source, n, 1);
    ASSERT_EQ(m.maps.levelCount(), 6);  // 32² down to 1²
    EXPECT_FLOAT_EQ(m.depth, source.depth);
    float worst = 0.0f;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            worst = std::max(worst, std::abs(m.maps.levels[0].at(i, j, kClassicHeight) - cliff.field.at(i, j)));
            const glm::vec3 normal(m.maps.levels[0].at(i, j, kClassicNormal), m.maps.levels[0].at(i, j, kClassicNormal + 1),
                                   m.maps.levels[0].at(i, j, kClassicNormal + 2));
            EXPECT_NEAR(glm::length(normal), 1.0f, 1e-5f);
            EXPECT_GT(normal.z, 0.0f);
            const BrdfParameters p = cliff.material.at({(i + 0.5f) / n, (j + 0.5f) / n});
            EXPECT_NEAR(m.maps.levels[0].at(i, j, kClassicAlbedo), p.albedo.r, 1e-6f);
        }
    // A hit at a vertex is exact up to Embree's float ray-triangle arithmetic (z within 1e-6 H).
    EXPECT_LT(worst, 1e-4f);
}

TEST(ClassicBake, AverageOverTheTexelAndBoxMipsStayInRange) {
    const MaterialSource source = parseSource({{"kind", "wool_twisted"}}, ".", "test wool");
    const ClassicMaterial m = bakeClassic(source, 16, 3);
    EXPECT_NO_THROW(validateClassicMaterial(m, "baked"));
    float lowest = 1.0f, highest = 0.0f;
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
            lowest = std::min(lowest, m.maps.levels[0].at(i, j, kClassicHeight));
            highest = std::max(highest, m.maps.levels[0].at(i, j, kClassicHeight));
        }
    EXPECT_LT(lowest, 0.5f);   // between the yarns: deep
    EXPECT_GT(highest, 0.8f);  // yarn crowns: near the top plane
}

TEST(ClassicBake, BadInputsAreRefusedWithAMessage) {
    const MaterialSource source = parseSource({{"kind", "cliff"}, {"resolution", 8}}, ".", "test cliff");
    EXPECT_THROW(bakeClassic(source, 24, 1), std::invalid_argument);  // not a power of two
    EXPECT_THROW(bakeClassic(source, 16, 0), std::invalid_argument);
}

TEST(ClassicShader, BrdfEqualsTheReferenceBrdfTimesTheCosine) {
    // Constant maps on a flat top (no parallax, no shadow): the flat render is π f(ωi, ωo) cosθi
    // (docs/conventions.md, "Radiance unit").
    BrdfParameters p;
    p.albedo = {0.7f, 0.4f, 0.2f};
    p.specular = 0.6f;
    p.f0 = {0.95f, 0.64f, 0.54f};
    p.roughness = 0.25f;
    const int n = 4;
    Texture level0{n, kClassicChannels, std::vector<float>(n * n * kClassicChannels)};
    for (int t = 0; t < n * n; ++t) {
        float* x = &level0.texels[size_t(t) * kClassicChannels];
        for (int c = 0; c < 3; ++c) x[kClassicAlbedo + c] = p.albedo[c], x[kClassicF0 + c] = p.f0[c];
        x[kClassicHeight] = 1.0f;
        x[kClassicNormal + 2] = 1.0f;
        x[kClassicSpecular] = p.specular;
        x[kClassicRoughness] = p.roughness;
    }
    ClassicMaterial m;
    m.depth = 0.1f;
    m.maps = buildMipChain(level0, 3);
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(m);
    const glm::vec2 pairs[][2] = {{{0.0f, 0.0f}, {0.0f, 0.0f}}, {{0.3f, 0.1f}, {-0.3f, -0.1f}}, {{0.6f, -0.2f}, {0.1f, 0.5f}},
                                  {{-0.9f, 0.1f}, {0.85f, -0.2f}}, {{0.2f, 0.7f}, {0.2f, 0.68f}}};
    for (const auto& [wi, wo] : pairs) {
        Shot shot;
        shot.mode = ShotMode::Flat;
        shot.wi = wi;
        shot.wo = wo;
        renderer.draw(shot);
        const Image image = renderer.readback();
        const glm::vec3 i3(wi, std::sqrt(1.0f - glm::dot(wi, wi))), o3(wo, std::sqrt(1.0f - glm::dot(wo, wo)));
        const glm::vec3 expected = 3.14159265f * evaluateBrdf(p, i3, o3) * i3.z;
        for (int c = 0; c < 3; ++c)  // float GLSL against float C++ of the same formula
            EXPECT_NEAR(image.pixels[c], expected[c], 1e-5f * std::max(1.0f, expected[c])) << wi.x << " " << wo.x << " channel " << c;
    }
}

}  // namespace
}  // namespace neumip::reference
