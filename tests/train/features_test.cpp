// Latents started from mesostructure features (NeuMipModel::startFromFeatures): every pyramid
// level and T_off hold the standardised features, constant channels keep their noise, and a
// chain that does not fit is refused naming the file.
#include <cmath>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "material/texture_io.h"
#include "train/model.h"

namespace neumip::train {
namespace {

ModelOptions smallModel() {
    ModelOptions o;
    o.resolution = 8;
    o.levels = 3;
    o.channels = 3;
    o.offsetChannels = 2;
    o.offsetLevels = 3;
    return o;
}

// Level 0: channel 0 = i, channel 1 = a constant, channel 2 = j; then box MIP levels.
std::vector<Texture> features() {
    Texture t;
    t.size = 8;
    t.channels = 3;
    t.texels.resize(8 * 8 * 3);
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) t.at(i, j, 0) = float(i), t.at(i, j, 1) = 0.5f, t.at(i, j, 2) = float(j);
    std::vector<Texture> chain{t};
    while (chain.back().size > 1) chain.push_back(boxDownsample(chain.back()));
    return chain;
}

TEST(StartFromFeatures, LevelsHoldTheStandardisedFeatures) {
    NeuMipModel model(smallModel(), 3);
    const torch::Tensor noiseBefore = model.pyramid()[0].select(1, 1).clone();
    model.startFromFeatures(features(), 2.0, "features.exr");
    // i over 0..7 has mean 3.5 and deviation sqrt(63/12) = 2.2913.
    const double k = 2.0 / std::sqrt(63.0 / 12.0);
    for (int s = 0; s < 3; ++s) {
        const int n = 8 >> s;
        auto a = model.pyramid()[s].accessor<float, 2>();
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                // A texel of level s averages level-0 texels i·2^s .. (i+1)·2^s - 1.
                const double mi = (i + 0.5) * (1 << s) - 0.5, mj = (j + 0.5) * (1 << s) - 0.5;
                EXPECT_NEAR(a[j * n + i][0], (mi - 3.5) * k, 1e-5) << s << ": " << i << "," << j;
                EXPECT_NEAR(a[j * n + i][2], (mj - 3.5) * k, 1e-5) << s << ": " << i << "," << j;
            }
    }
    EXPECT_TRUE(torch::equal(model.pyramid()[0].select(1, 1), noiseBefore)) << "a constant feature carries nothing";
    auto off = model.offsetTexture().accessor<float, 2>();
    EXPECT_NEAR(off[3 * 8 + 5][0], (5 - 3.5) * k, 1e-5);
    EXPECT_FLOAT_EQ(off[3 * 8 + 5][1], 0.0f) << "T_off starts at zero where no feature fills it";
}

TEST(StartFromFeatures, RefusesWhatDoesNotFit) {
    NeuMipModel model(smallModel(), 3);
    std::vector<Texture> chain = features();
    auto message = [&](const std::vector<Texture>& c) {
        try {
            model.startFromFeatures(c, 1.0, "f.exr");
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    std::vector<Texture> tooFew(chain.begin(), chain.begin() + 2);
    EXPECT_EQ(message(tooFew), "f.exr: 2 MIP levels, the model has 3");
    std::vector<Texture> wrongSize(chain.begin() + 1, chain.end());
    EXPECT_EQ(message(wrongSize), "f.exr: level 0 is 4 texels wide, the model's resolution is 8");
    chain[1].texels[5] = std::nanf("");
    EXPECT_EQ(message(chain), "f.exr: MIP level 1 holds a non-finite value");
}

}  // namespace
}  // namespace neumip::train
