// The trainer's forward pass equals the plain C++ evaluation of M (model/evaluate.h) on the same
// weights (NEUMIP.md §7).
#include <random>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "material/test_material.h"
#include "model/evaluate.h"
#include "model/offset.h"
#include "scene/footprint.h"
#include "train/model.h"

namespace neumip::train {
namespace {

ModelOptions optionsOf(const Material& m) {
    ModelOptions o;
    o.resolution = m.pyramid.resolution;
    o.levels = m.pyramid.levelCount();
    o.channels = m.pyramid.channels;
    o.offset = m.offset.has_value();
    if (m.offset) {
        o.offsetChannels = m.offset->texture.channels;
        o.offsetLevels = m.offset->texture.levelCount();
        o.minCos = m.offset->minCos;
        o.offsetHidden = m.offset->network.layers.front().outputs;
        o.offsetLayers = int(m.offset->network.layers.size());
        o.offsetSteps = m.offset->steps;
        if (m.offset->march) {
            o.marchSamples = m.offset->march->samples;
            o.marchDepth = m.offset->march->depth;
        }
    }
    o.hidden = m.decoder.layers.front().outputs;
    o.layers = int(m.decoder.layers.size());
    o.decoderLayout = m.decoderLayout;
    return o;
}

// The small test material most cases use: 32² texels, 4 levels, its own seed.
TestMaterialOptions smallMaterialOptions(uint32_t seed) {
    TestMaterialOptions o;
    o.resolution = 32;
    o.levels = 4;
    o.seed = seed;
    return o;
}

glm::vec3 hemisphere(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const float z = 0.02f + 0.98f * unit(rng), phi = 6.2831853f * unit(rng), r = std::sqrt(1 - z * z);
    return {r * std::cos(phi), r * std::sin(phi), z};
}

void compareAtRandomQueries(const Material& material, double directionScale = 1.0) {
    ModelOptions options = optionsOf(material);
    options.directionScale = directionScale;
    NeuMipModel model(options);
    model.loadFrom(material);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int B = 4000, L = material.pyramid.levelCount();
    std::vector<Query> queries(B);
    QueryBatch q{torch::empty({B, 2}), torch::empty({B}), torch::empty({B, 3}), torch::empty({B, 3})};
    for (int b = 0; b < B; ++b) {
        Query& x = queries[b];
        x.uv = {3 * unit(rng) - 1, 3 * unit(rng) - 1};  // outside one period too: GL_REPEAT
        // log2(σ/σ0) from -1 to L + 0.5: clamped below level 0 and above level L - 1.
        x.sigma = material.baseRadius * std::exp2(-1.0f + (L + 1.5f) * unit(rng));
        x.wi = hemisphere(rng);
        x.wo = hemisphere(rng);
        q.uv[b][0] = x.uv.x, q.uv[b][1] = x.uv.y;
        q.level[b] = pyramidLevel(x.sigma, material.baseRadius, L);
        q.wi[b][0] = x.wi.x, q.wi[b][1] = x.wi.y, q.wi[b][2] = x.wi.z;
        q.wo[b][0] = x.wo.x, q.wo[b][1] = x.wo.y, q.wo[b][2] = x.wo.z;
    }
    torch::NoGradGuard guard;
    auto rgb = model.forward(q).contiguous();
    auto a = rgb.accessor<float, 2>();
    int nonzero = 0;
    for (int b = 0; b < B; ++b) {
        const glm::vec3 e = evaluate(material, queries[b]);
        for (int c = 0; c < 3; ++c) {
            // 1e-5 relative: both sides run the same float formulas in different summation
            // orders (a few ulps per stage). Near 0 the head's exp(x) - 1 keeps only the absolute
            // rounding of exp near 1 (one ulp, 1.2e-7, on each side, times the shadow factor
            // <= 1.1, so up to 2.6e-7): hence the scale is at least 0.03 (1e-5 * 0.03 = 3e-7).
            EXPECT_NEAR(a[b][c], e[c], 1e-5f * std::max(std::abs(e[c]), 0.03f))
                << "query " << b << " channel " << c << " level " << q.level[b].item<float>();
            nonzero += e[c] > 0;
        }
    }
    EXPECT_GT(nonzero, B / 2) << "the test material should light most queries";
}

TEST(TrainerForward, EqualsPlainEvaluationWithOffset) {
    TestMaterialOptions o;
    o.resolution = 64;
    o.levels = 6;
    o.offset = true;
    compareAtRandomQueries(makeTestMaterial(o));
}

TEST(TrainerForward, EqualsPlainEvaluationWithoutOffset) {
    TestMaterialOptions o = smallMaterialOptions(5);
    o.offset = false;
    compareAtRandomQueries(makeTestMaterial(o));
}

TEST(TrainerForward, EqualsPlainEvaluationWithHalfVectorAndFactoredCosine) {
    TestMaterialOptions o = smallMaterialOptions(7);
    o.decoderLayout.directions = {DirectionInput::Wi, DirectionInput::Wo, DirectionInput::Half};
    o.decoderLayout.cosineFactored = true;
    compareAtRandomQueries(makeTestMaterial(o));
}

TEST(TrainerForward, EqualsPlainEvaluationWithLightRead) {
    // The decoder's lookups on the shadow ray follow the last of two offset steps' depth.
    TestMaterialOptions o = smallMaterialOptions(8);
    o.offsetSteps = 2;
    o.decoderLayout.directions = {DirectionInput::Wi, DirectionInput::Wo, DirectionInput::Half};
    o.decoderLayout.cosineFactored = true;
    o.decoderLayout.lightRead = LightRead{{0.5f, 1.0f}, 0.2f};
    compareAtRandomQueries(makeTestMaterial(o));
}

TEST(TrainerForward, EqualsPlainEvaluationWithNetworksOfDifferentDepths) {
    // --layers and --offset-layers apart: a 3-layer decoder beside a 4-layer offset network.
    TestMaterialOptions o = smallMaterialOptions(9);
    o.hiddenLayers = 2;
    o.offsetHiddenLayers = 3;
    const Material m = makeTestMaterial(o);
    ASSERT_EQ(m.decoder.layers.size(), 3u);
    ASSERT_EQ(m.offset->network.layers.size(), 4u);
    compareAtRandomQueries(m);
}

TEST(TrainerForward, EqualsPlainEvaluationWithThreeOffsetSteps) {
    TestMaterialOptions o = smallMaterialOptions(5);
    o.offsetSteps = 3;
    const Material m = makeTestMaterial(o);
    // The steps matter: some lookups move when the depth is read again where the first step landed.
    Material oneStep = m;
    oneStep.offset->steps = 1;
    int moved = 0;
    for (int k = 0; k < 64; ++k) {
        const glm::vec2 uv(0.013f * k, 0.029f * k);
        const glm::vec3 wo = glm::normalize(glm::vec3(0.7f, -0.4f, 0.35f));
        moved += glm::distance(offsetUv(*m.offset, uv, 0.0f, wo), offsetUv(*oneStep.offset, uv, 0.0f, wo)) > 1e-4f;
    }
    EXPECT_GT(moved, 32);
    compareAtRandomQueries(m);
}

TEST(TrainerForward, EqualsPlainEvaluationWithAnOffsetMarch) {
    // The batched search without gradients, then the bracketing pair again with them, must land
    // where the plain march of model/offset.cpp does; with light reads that follow its depth.
    TestMaterialOptions o = smallMaterialOptions(23);
    o.marchSamples = 8;
    o.marchDepth = 0.2f;
    o.decoderLayout.lightRead = LightRead{{0.5f}, 0.2f};
    compareAtRandomQueries(makeTestMaterial(o));
}

TEST(TrainerForward, OffsetMarchPassesGradientsToTheSurface) {
    // The hit depends on the two bracketing surface depths, so the offset network and T_off get
    // gradients through it.
    TestMaterialOptions o = smallMaterialOptions(29);
    o.marchSamples = 6;
    o.marchDepth = 0.2f;
    const Material m = makeTestMaterial(o);
    NeuMipModel model(optionsOf(m));
    model.loadFrom(m);
    model.setOffsetFrozen(false);
    const int B = 256;
    QueryBatch q;
    q.uv = torch::rand({B, 2});
    q.level = torch::zeros({B});
    q.wi = torch::tensor({0.3f, 0.2f, 0.9327379f}).repeat({B, 1});
    q.wo = torch::tensor({0.8f, -0.3f, 0.5196152f}).repeat({B, 1});
    model.forward(q).sum().backward();
    double offsetGradient = 0.0;
    for (auto& p : model.offsetNetwork()->parameters()) offsetGradient += p.grad().abs().sum().item<double>();
    EXPECT_GT(offsetGradient, 0.0);
    EXPECT_TRUE(std::isfinite(offsetGradient));
}

TEST(TrainerForward, EqualsPlainEvaluationWithASmallerMinCos) {
    // --min-cos 0.2: H divides by max(wo.z, 0.2), so views below ~53 degrees of elevation shift
    // further than with the paper's 0.6; the trainer must read min_cos as the file does.
    TestMaterialOptions o = smallMaterialOptions(17);
    Material m = makeTestMaterial(o);
    Material paper = m;
    m.offset->minCos = 0.2f;
    const glm::vec3 grazing = glm::normalize(glm::vec3(0.9f, 0.3f, 0.25f));
    EXPECT_GT(glm::distance(offsetUv(*m.offset, {0.3f, 0.6f}, 0.0f, grazing),
                            offsetUv(*paper.offset, {0.3f, 0.6f}, 0.0f, grazing)), 1e-4f);
    compareAtRandomQueries(m);
}

TEST(TrainerForward, DirectionScaleIsFoldedIntoTheExportedDecoder) {
    // --direction-scale trains on scaled directions; loadFrom divides the first layer's direction
    // weights by the scale and toMaterial multiplies them back, so the forward pass and the file
    // mean the same M.
    TestMaterialOptions o = smallMaterialOptions(13);
    o.decoderLayout.directions = {DirectionInput::Wi, DirectionInput::Wo, DirectionInput::Half};
    o.decoderLayout.cosineFactored = true;
    const Material m = makeTestMaterial(o);
    compareAtRandomQueries(m, 4.0);

    ModelOptions options = optionsOf(m);
    options.directionScale = 4.0;
    NeuMipModel model(options);
    model.loadFrom(m);
    // The decoder's first parameter is its first layer's weight [outputs, inputs].
    auto first = model.decoder()->parameters().front().detach();
    const DenseLayer& stored = m.decoder.layers.front();
    // Inside the model the direction columns are a quarter of the file's, the latents' unchanged.
    EXPECT_NEAR(first[0][0].item<float>(), stored.weight[0] / 4.0f, 1e-7f);
    EXPECT_FLOAT_EQ(first[0][6].item<float>(), stored.weight[6]);
    const Material exported = model.toMaterial(m.name, m.baseRadius);
    ASSERT_EQ(exported.decoder.layers.front().weight.size(), stored.weight.size());
    for (size_t k = 0; k < stored.weight.size(); ++k)
        EXPECT_NEAR(exported.decoder.layers.front().weight[k], stored.weight[k], 1e-6f * std::abs(stored.weight[k]) + 1e-9f)
            << "weight " << k;
}

// A frozen T_off's levels are derived once, and derived again when the texture is written.
TEST(TrainerForward, FrozenOffsetLevelsFollowWritesToTheTexture) {
    ModelOptions options;
    options.resolution = 8;
    options.levels = 3;
    NeuMipModel model(options);
    model.setOffsetFrozen(true);
    const auto before = model.offsetLevels();
    EXPECT_TRUE(model.offsetLevels()[2].equal(before[2]));
    {
        torch::NoGradGuard guard;
        model.offsetTexture().copy_(torch::ones_like(model.offsetTexture()) * 2.0);
    }
    const auto after = model.offsetLevels();
    ASSERT_EQ(after.size(), 3u);
    for (const auto& level : after) EXPECT_TRUE(level.allclose(torch::full_like(level, 2.0))) << level.sizes();
}

// The curriculum's end with --bake-pyramid-blur: the levels take the blur the decoder saw, so the
// output is the same one step later without it.
TEST(TrainerForward, BakedPyramidBlurLeavesTheOutputUnchanged) {
    const Material material = makeTestMaterial(smallMaterialOptions(5));
    NeuMipModel model(optionsOf(material));
    model.loadFrom(material);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int B = 2000, L = material.pyramid.levelCount();
    QueryBatch q{torch::empty({B, 2}), torch::empty({B}), torch::empty({B, 3}), torch::empty({B, 3})};
    for (int b = 0; b < B; ++b) {
        const glm::vec3 wi = hemisphere(rng), wo = hemisphere(rng);
        q.uv[b][0] = unit(rng), q.uv[b][1] = unit(rng);
        q.level[b] = (L - 1) * unit(rng);
        q.wi[b][0] = wi.x, q.wi[b][1] = wi.y, q.wi[b][2] = wi.z;
        q.wo[b][0] = wo.x, q.wo[b][1] = wo.y, q.wo[b][2] = wo.z;
    }
    torch::NoGradGuard guard;
    const auto sharp = model.forward(q);
    model.pyramidBlurSigma = 1.5;  // levels 0-2 blurred (σ 1.5, 0.75, 0.375 texels), level 3 not
    const auto blurred = model.forward(q);
    // Otherwise the comparison below would pass without a bake.
    ASSERT_GT((blurred - sharp).abs().max().item<double>(), 1e-3);
    model.bakePyramidBlur(1.5);
    EXPECT_EQ(model.pyramidBlurSigma, 0.0);
    const auto baked = model.forward(q);
    // The same float blur, then the same lookups and networks: a few ulps of the latents.
    EXPECT_LT((baked - blurred).abs().max().item<double>(), 1e-5 * std::max(1.0, blurred.abs().max().item<double>()));
}

}  // namespace
}  // namespace neumip::train
