// The fused network operation against torch's Linear and ReLU modules (differentiated by
// autograd): outputs and the gradients of the input, every weight and every bias.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "train/fused_mlp.h"
#include "train/model.h"

namespace neumip::train {
namespace {

// Both sides sum the same float products in different orders (torch's matrix products block
// and vectorise differently): over sums of up to 16384 terms of order 1 the differences stay
// a few 1e-6 of the largest value, so 1e-5 of it separates a reordering from a wrong term.
void expectClose(const torch::Tensor& a, const torch::Tensor& b, const std::string& what) {
    ASSERT_EQ(a.sizes(), b.sizes()) << what;
    const double scale = std::max(1e-3, b.abs().max().item<double>());
    EXPECT_LE((a - b).abs().max().item<double>(), 1e-5 * scale) << what;
}

struct Shape {
    int inputs, hidden, layers, outputs;
    int64_t batch;
};

void compareWithTorch(const Shape& s) {
    SCOPED_TRACE(testing::Message() << s.inputs << " -> " << s.layers << " x " << s.hidden << " -> " << s.outputs
                                    << ", batch " << s.batch);
    torch::manual_seed(11);
    torch::nn::Sequential net;
    int width = s.inputs;
    for (int k = 0; k < s.layers; ++k) {
        const bool last = k == s.layers - 1;
        net->push_back(torch::nn::Linear(width, last ? s.outputs : s.hidden));
        if (!last) net->push_back(torch::nn::ReLU());
        width = s.hidden;
    }
    std::vector<torch::Tensor> weights, biases;
    for (auto& m : net->children()) {
        auto l = std::dynamic_pointer_cast<torch::nn::LinearImpl>(m);
        if (!l) continue;
        weights.push_back(l->weight);
        biases.push_back(l->bias);
    }
    // Inputs of both signs and a few exact zeros, so that ReLU masks both ways in every layer.
    auto x = torch::randn({s.batch, s.inputs});
    x.slice(0, 0, std::min<int64_t>(s.batch, 3)).zero_();
    auto upstream = torch::randn({s.batch, s.outputs});

    auto xTorch = x.clone().requires_grad_(true);
    auto yTorch = net->forward(xTorch);
    (yTorch * upstream).sum().backward();
    std::vector<torch::Tensor> expected{xTorch.grad().clone()};
    for (size_t k = 0; k < weights.size(); ++k) {
        expected.push_back(weights[k].grad().clone());
        expected.push_back(biases[k].grad().clone());
    }
    net->zero_grad(true);

    auto xFused = x.clone().requires_grad_(true);
    auto yFused = fusedMlp(xFused, weights, biases);
    expectClose(yFused, yTorch.detach(), "output");
    (yFused * upstream).sum().backward();
    expectClose(xFused.grad(), expected[0], "input gradient");
    for (size_t k = 0; k < weights.size(); ++k) {
        expectClose(weights[k].grad(), expected[1 + 2 * k], "weight gradient of layer " + std::to_string(k));
        expectClose(biases[k].grad(), expected[2 + 2 * k], "bias gradient of layer " + std::to_string(k));
    }
}

// The shipped networks (decoder 13 -> 4 x 32 -> 6, offset 9 -> 4 x 16 -> 1, specular's 4 x 25),
// widths that are not whole vectors, wider than one block of columns, and batches with a
// remainder of rows that the 8-row blocks do not cover.
TEST(FusedMlp, MatchesTorchModulesForwardAndBackward) {
    for (const Shape& s : {Shape{13, 32, 4, 6, 16384}, Shape{9, 16, 4, 1, 1000}, Shape{13, 25, 4, 6, 4099},
                           Shape{3, 48, 3, 35, 13}, Shape{40, 7, 2, 2, 1}, Shape{5, 64, 1, 17, 77}})
        compareWithTorch(s);
}

TEST(FusedMlp, LeavesTheInputGradientOutWhenTheInputNeedsNone) {
    torch::manual_seed(2);
    auto w = torch::randn({4, 3}).requires_grad_(true), b = torch::randn({4}).requires_grad_(true);
    auto x = torch::randn({10, 3});
    fusedMlp(x, {w}, {b}).sum().backward();
    EXPECT_FALSE(x.grad().defined());
    ASSERT_TRUE(w.grad().defined());
    expectClose(b.grad(), torch::full({4}, 10.0f), "bias gradient of a sum");
}

TEST(FusedMlp, RefusesMismatchedLayers) {
    auto x = torch::randn({4, 3});
    EXPECT_THROW(fusedMlp(x, {torch::randn({5, 2})}, {torch::randn({5})}), c10::Error);
    EXPECT_THROW(fusedMlp(x, {torch::randn({5, 3})}, {torch::randn({4})}), c10::Error);
    EXPECT_THROW(fusedMlp(x, {torch::randn({5, 3})}, {}), c10::Error);
}

// The whole model with fused networks computes what it computes with torch's modules, and
// trains the same parameters to the same gradients.
TEST(FusedMlp, ModelForwardAndGradientsEqualTheTorchModules) {
    ModelOptions options;
    options.resolution = 16;
    options.levels = 3;
    options.hidden = 32;
    options.offsetHidden = 16;
    options.decoderLayout.directions = {DirectionInput::Wi, DirectionInput::Wo, DirectionInput::Half};
    options.decoderLayout.cosineFactored = true;
    ModelOptions torchOptions = options;
    torchOptions.fusedMlp = false;
    NeuMipModel fused(options, 5), plain(torchOptions, 5), plainReversed(torchOptions, 5);
    torch::manual_seed(9);
    const int64_t B = 517;
    auto direction = [&] {
        auto xy = (torch::rand({B, 2}) - 0.5) * 1.2;
        return torch::cat({xy, torch::sqrt(1 - (xy * xy).sum(1, true))}, 1);
    };
    QueryBatch q{torch::rand({B, 2}) * 3, torch::rand({B}) * 2, direction(), direction()};
    QueryBatch reversed{q.uv.flip(0), q.level.flip(0), q.wi.flip(0), q.wo.flip(0)};
    auto yFused = fused.forward(q), yPlain = plain.forward(q);
    expectClose(yFused, yPlain.detach(), "model output");
    yFused.sum().backward();
    yPlain.sum().backward();
    plainReversed.forward(reversed).sum().backward();
    const auto pf = fused.named_parameters(), pp = plain.named_parameters(), pr = plainReversed.named_parameters();
    ASSERT_EQ(pf.size(), pp.size());
    for (const auto& item : pf) {
        const torch::Tensor& g = item.value().grad();
        const torch::Tensor& h = pp[item.key()].grad();
        ASSERT_EQ(g.defined(), h.defined()) << item.key();
        if (!g.defined()) continue;
        // A gradient summed over the batch can cancel (the offset head's bias: terms of both signs
        // whose sum is ~1e-2), and then its rounding is a fraction of the terms, not of the sum.
        // Torch's own modules on the batch in reverse order measure that rounding: the fused
        // operation, a third summation order, may differ from torch by 4x what torch differs
        // from itself. A wrong or missing term is off by the size of the gradient, not its rounding.
        const double reorder = (h - pr[item.key()].grad()).abs().max().item<double>();
        const double scale = std::max(1e-3, h.abs().max().item<double>());
        EXPECT_LE((g - h).abs().max().item<double>(), std::max(1e-5 * scale, 4 * reorder)) << item.key();
    }
}

}  // namespace
}  // namespace neumip::train
