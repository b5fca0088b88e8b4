#include "train/loss.h"

namespace neumip::train {

const char* lossName(Loss loss) {
    switch (loss) {
        case Loss::L1: return "l1";
        case Loss::MseL1: return "mse+0.1l1";
        case Loss::Log: return "log";
        case Loss::RelMse: return "relmse";
    }
    return "?";
}

torch::Tensor trainingLoss(const torch::Tensor& prediction, const torch::Tensor& target, Loss loss, double logKnee) {
    auto d = prediction - target;
    if (loss == Loss::L1) return d.abs().mean();
    if (loss == Loss::MseL1) return d.square().mean() + 0.1 * d.abs().mean();
    // Log space: the clamp keeps log1p defined where the head without its max(0, ·) goes below
    // -0.1 (it reaches down to minus the shadow factor). K log1p(v / K) has slope 1 at 0 for any
    // knee K, so dim values weigh the same whatever K is, and only the highlights' weight moves.
    if (loss == Loss::Log) {
        const double k = logKnee;
        auto logError = k * (torch::log1p(torch::clamp_min(prediction, -0.1) / k) - torch::log1p(target / k));
        return logError.square().mean() + 0.01 * d.abs().mean();
    }
    // Relative MSE with the prediction's (detached) scale: log1p's weighting, (y - t)² / (1 + y)²
    // near the optimum, but minimised by the mean of noisy targets, not exp(E[log1p t]) - 1,
    // which lies below the mean of a Monte Carlo estimate (Jensen); a 12-spp highlight is such a
    // target.
    auto scale = 1.0 + torch::clamp_min(prediction.detach(), 0.0);
    return (d / scale).square().mean() + 0.01 * d.abs().mean();
}

// The log loss is the NeuMIP authors' comb1, on the head without its max(0, ·), which its clamp
// at -0.1 and its L1 term pull back up; relmse follows it.
bool usesSignedHead(Loss loss) { return loss == Loss::Log || loss == Loss::RelMse; }

}  // namespace neumip::train
