// The hand-written trilinear lookup and its backward against the same formula built from plain
// torch operations (differentiated by autograd).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "train/texture_lookup.h"

namespace neumip::train {
namespace {

torch::Tensor referenceLookup(const std::vector<torch::Tensor>& levels, const torch::Tensor& uv,
                              const torch::Tensor& level) {
    const int L = int(levels.size());
    auto l0 = torch::floor(level).clamp(0, L - 1);
    auto t = (level - l0).clamp(0, 1);
    auto l1 = (l0 + 1).clamp_max(L - 1);
    torch::Tensor out;
    for (int s = 0; s < L; ++s) {
        const int n = int(std::lround(std::sqrt(double(levels[s].size(0)))));
        auto x = uv.select(1, 0) * n - 0.5, y = uv.select(1, 1) * n - 0.5;
        auto x0 = torch::floor(x).detach(), y0 = torch::floor(y).detach();
        auto fx = (x - x0).unsqueeze(1), fy = (y - y0).unsqueeze(1);
        auto i0 = torch::remainder(x0, n).to(torch::kLong), i1 = torch::remainder(x0 + 1, n).to(torch::kLong);
        auto j0 = torch::remainder(y0, n).to(torch::kLong), j1 = torch::remainder(y0 + 1, n).to(torch::kLong);
        auto tap = [&](const torch::Tensor& i, const torch::Tensor& j) { return levels[s].index_select(0, j * n + i); };
        auto bilinear = (1 - fy) * ((1 - fx) * tap(i0, j0) + fx * tap(i1, j0)) + fy * ((1 - fx) * tap(i0, j1) + fx * tap(i1, j1));
        auto w = ((l0 == s).to(torch::kFloat) * (1 - t) + (l1 == s).to(torch::kFloat) * t * (l1 != l0).to(torch::kFloat))
                     .unsqueeze(1);
        out = s == 0 ? w * bilinear : out + w * bilinear;
    }
    return out;
}

// Both sides sum the same float products in different orders: differences are a few ulps of
// values of order 1, far below 1e-5.
void expectClose(const torch::Tensor& a, const torch::Tensor& b, const char* what) {
    const double scale = std::max(1.0, b.abs().max().item<double>());
    EXPECT_LE((a - b).abs().max().item<double>(), 1e-5 * scale) << what;
}

TEST(TextureLookup, MatchesTorchReferenceForwardAndBackward) {
    torch::manual_seed(3);
    const int c = 5;
    std::vector<torch::Tensor> levels;
    for (int n : {8, 4, 2}) levels.push_back(torch::randn({n * n, c}).requires_grad_(true));
    const int B = 2000;
    // uv outside [0, 1) checks the wrap; levels include exact integers, 0 and the top (L - 1).
    auto uv = (torch::rand({B, 2}) * 5 - 2).requires_grad_(true);
    auto level = torch::rand({B}) * 2.0;
    level.slice(0, 0, 100).fill_(0.0);
    level.slice(0, 100, 200).fill_(1.0);
    level.slice(0, 200, 300).fill_(2.0);
    auto g = torch::randn({B, c});

    auto out = trilinearLookup(levels, uv, level);
    auto grads = torch::autograd::grad({out}, {levels[0], levels[1], levels[2], uv}, {g});
    auto ref = referenceLookup(levels, uv, level);
    auto refGrads = torch::autograd::grad({ref}, {levels[0], levels[1], levels[2], uv}, {g});

    expectClose(out, ref, "values");
    for (int s = 0; s < 3; ++s) expectClose(grads[s], refGrads[s], "texture gradient");
    expectClose(grads[3], refGrads[3], "uv gradient");
}

TEST(TextureLookup, TexelCentresReadTheTexel) {
    // At (i + 0.5) / N, v-up row j, a level returns texel (i, j) exactly (GL texel centres).
    const int n = 4, c = 2;
    auto tex = torch::arange(n * n * c, torch::kFloat).view({n * n, c});
    auto uv = torch::tensor({(1 + 0.5f) / n, (2 + 0.5f) / n}).view({1, 2});
    auto out = trilinearLookup({tex}, uv, torch::zeros({1}));
    EXPECT_FLOAT_EQ(out[0][0].item<float>(), tex[2 * n + 1][0].item<float>());
    EXPECT_FLOAT_EQ(out[0][1].item<float>(), tex[2 * n + 1][1].item<float>());
}

}  // namespace
}  // namespace neumip::train
