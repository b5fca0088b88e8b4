// Export then load gives the same numbers, and the loaded material computes what the trained
// model computed.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "material/material.h"
#include "train/model.h"

namespace neumip::train {
namespace {

std::filesystem::path scratch(const char* name) {
    auto dir = std::filesystem::temp_directory_path() / "neumip-train-tests" / name;
    std::filesystem::remove_all(dir);
    return dir;
}

// Writes `m` into a fresh folder (half or float latents) and loads it back.
Material saveAndLoad(const Material& m, const char* name, bool half) {
    const auto folder = scratch(name) / "m.neumip";
    saveMaterial(m, folder, half);
    return loadMaterial(folder);
}

ModelOptions smallModel() {
    ModelOptions o;
    o.resolution = 16;
    o.levels = 5;
    o.offsetLevels = 5;
    return o;
}

// A model with every tensor non-trivial (the offset texture starts at zero in training).
NeuMipModel randomModel() {
    NeuMipModel model(smallModel(), 4);
    torch::NoGradGuard guard;
    model.offsetTexture().copy_(torch::randn_like(model.offsetTexture()) * 0.3);
    model.setOffsetFrozen(true);
    return model;
}

QueryBatch randomQueries(int B, int levels) {
    torch::manual_seed(9);
    auto wo = torch::randn({B, 3});
    wo.select(1, 2).abs_().add_(0.05);
    wo = wo / wo.norm(2, 1, true);
    auto wi = torch::randn({B, 3});
    wi.select(1, 2).abs_().add_(0.05);
    wi = wi / wi.norm(2, 1, true);
    return {torch::rand({B, 2}) * 2 - 0.5, torch::rand({B}) * (levels - 1), wi.contiguous(), wo.contiguous()};
}

void expectSameTexture(const Texture& a, const Texture& b) {
    ASSERT_EQ(a.size, b.size);
    ASSERT_EQ(a.channels, b.channels);
    ASSERT_EQ(a.texels.size(), b.texels.size());
    for (size_t k = 0; k < a.texels.size(); ++k) ASSERT_EQ(a.texels[k], b.texels[k]) << "texel value " << k;
}

void expectSameMlp(const Mlp& a, const Mlp& b) {
    ASSERT_EQ(a.layers.size(), b.layers.size());
    for (size_t k = 0; k < a.layers.size(); ++k) {
        EXPECT_EQ(a.layers[k].weight, b.layers[k].weight) << "layer " << k;
        EXPECT_EQ(a.layers[k].bias, b.layers[k].bias) << "layer " << k;
    }
}

TEST(TrainerExport, FloatFileRoundTripIsExact) {
    NeuMipModel model = randomModel();
    const Material exported = model.toMaterial("roundtrip", 0.5f);
    const Material loaded = saveAndLoad(exported, "float", false);
    EXPECT_EQ(loaded.name, "roundtrip");
    EXPECT_EQ(loaded.baseRadius, 0.5f);
    ASSERT_EQ(loaded.pyramid.levelCount(), 5);
    for (int s = 0; s < 5; ++s) expectSameTexture(loaded.pyramid.levels[s], exported.pyramid.levels[s]);
    ASSERT_TRUE(loaded.offset.has_value());
    ASSERT_EQ(loaded.offset->texture.levelCount(), 5);
    for (int s = 0; s < 5; ++s) expectSameTexture(loaded.offset->texture.levels[s], exported.offset->texture.levels[s]);
    expectSameMlp(loaded.offset->network, exported.offset->network);
    expectSameMlp(loaded.decoder, exported.decoder);
    EXPECT_EQ(loaded.offset->minCos, 0.6f);
}

TEST(TrainerExport, LoadedMaterialComputesWhatTheModelComputed) {
    NeuMipModel model = randomModel();
    NeuMipModel loaded(smallModel(), 99);  // other seed: every number must come from the file
    loaded.loadFrom(saveAndLoad(model.toMaterial("forward", 0.5f), "forward", false));
    const QueryBatch q = randomQueries(3000, 5);
    torch::NoGradGuard guard;
    auto a = model.forward(q), b = loaded.forward(q);
    // The model derives offset levels 1+ with avg_pool2d, the file holds buildMipChain's: the
    // same 2x2 means summed in another order (ulps), amplified a little by the networks.
    const double scale = std::max(1.0, a.abs().max().item<double>());
    EXPECT_LE((a - b).abs().max().item<double>(), 1e-5 * scale);
    EXPECT_GT(a.abs().max().item<double>(), 1e-3) << "the random model should not be black";
}

TEST(TrainerExport, HalfFileKeepsHalfPrecision) {
    NeuMipModel model = randomModel();
    const Material exported = model.toMaterial("half", 0.5f);
    const Material loaded = saveAndLoad(exported, "half", true);
    for (int s = 0; s < 5; ++s) {
        const auto& a = loaded.pyramid.levels[s].texels;
        const auto& b = exported.pyramid.levels[s].texels;
        ASSERT_EQ(a.size(), b.size());
        for (size_t k = 0; k < a.size(); ++k)
            // Half keeps 11 significant bits: round to nearest is within 2^-11 relative (plus the
            // smallest subnormal for values near 0).
            ASSERT_NEAR(a[k], b[k], std::ldexp(std::abs(b[k]), -11) + 6e-8f) << "level " << s << " value " << k;
    }
    expectSameMlp(loaded.decoder, exported.decoder);  // networks live in JSON as floats
}

}  // namespace
}  // namespace neumip::train
