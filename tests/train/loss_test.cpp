// The training losses on noisy targets: what constant each one settles on.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "train/loss.h"

namespace neumip::train {
namespace {

// Fits one constant to the targets by Adam and returns it.
double fittedConstant(const torch::Tensor& targets, Loss loss, double logKnee = 1.0) {
    auto y = torch::full({1}, 1.0, torch::requires_grad());
    torch::optim::Adam adam({y}, torch::optim::AdamOptions(0.05));
    for (int step = 0; step < 1500; ++step) {
        adam.zero_grad();
        trainingLoss(y.expand_as(targets), targets, loss, logKnee).backward();
        adam.step();
    }
    return y.item<double>();
}

// A Monte Carlo estimate of a highlight is right-skewed: most samples miss it, a few carry
// most of its energy. Exponential targets of mean 5 stand for such pixels.
torch::Tensor skewedTargets() {
    torch::manual_seed(7);
    return torch::empty({20000}).exponential_(1.0 / 5.0);
}

TEST(TrainingLoss, RelativeMseSettlesOnTheMeanOfNoisyTargets) {
    const auto t = skewedTargets();
    const double mean = t.mean().item<double>();
    // The 0.01 L1 term pulls towards the median by ~1 % here: 0.01 (P(t < y) - P(t > y)) against
    // the relative term's 2 (y - mean) / (1 + y)^2.
    EXPECT_NEAR(fittedConstant(t, Loss::RelMse), mean, 0.02 * mean);
}

TEST(TrainingLoss, LogLossSettlesBelowTheMeanOfNoisyTargets) {
    // Why relmse exists: MSE in log1p space is minimised by exp(E[log1p t]) - 1, which for these
    // targets is 3.45 (e^0.2 E1(0.2) = 1.493 in log space), 31 % below their mean.
    const auto t = skewedTargets();
    const double mean = t.mean().item<double>();
    const double fitted = fittedConstant(t, Loss::Log);
    EXPECT_LT(fitted, 0.75 * mean);
    EXPECT_NEAR(fitted, std::expm1(torch::log1p(t).mean().item<double>()), 0.05 * mean);
}

TEST(TrainingLoss, LogKneeMovesTheLogLossTowardsTheMean) {
    // With knee K the log loss is minimised by K expm1(E[log1p(t / K)]): 3.45 at K = 1, closer to
    // the mean 5 at K = 4, and the mean itself once K dwarfs the targets (the loss turns into MSE).
    const auto t = skewedTargets();
    const double mean = t.mean().item<double>();
    // K = 1's optimum, which the fit reaches (LogLossSettlesBelowTheMeanOfNoisyTargets).
    const double atOne = std::expm1(torch::log1p(t).mean().item<double>());
    const double atFour = fittedConstant(t, Loss::Log, 4.0);
    EXPECT_NEAR(atFour, 4.0 * std::expm1(torch::log1p(t / 4.0).mean().item<double>()), 0.05 * mean);
    EXPECT_GT(atFour, atOne + 0.1 * mean);
    EXPECT_LT(atFour, 0.95 * mean);
    EXPECT_NEAR(fittedConstant(t, Loss::Log, 1000.0), mean, 0.03 * mean);
}

TEST(TrainingLoss, LogKneeLeavesDimValuesWeighedAsBefore) {
    // K log1p(v / K) has slope 1 at 0: on values far below 1 every knee gives the same loss.
    torch::manual_seed(3);
    const auto t = torch::rand({1000}) * 0.01, y = torch::rand({1000}) * 0.01;
    const double atOne = trainingLoss(y, t, Loss::Log, 1.0).item<double>();
    const double atEight = trainingLoss(y, t, Loss::Log, 8.0).item<double>();
    EXPECT_NEAR(atEight, atOne, 0.03 * atOne);
    // ...while a highlight's error weighs (1 + t)² / (1 + t / K)² more: at t = 4 and K = 8,
    // (5 / 1.5)² = 11.1 times; the 0.01 L1 term (0.001 here) is taken off both.
    const auto bright = torch::full({1}, 4.0), brighter = torch::full({1}, 4.1);
    const double oneBright = trainingLoss(brighter, bright, Loss::Log, 1.0).item<double>() - 0.001;
    const double eightBright = trainingLoss(brighter, bright, Loss::Log, 8.0).item<double>() - 0.001;
    EXPECT_NEAR(eightBright / oneBright, 11.1, 0.5);
}

TEST(TrainingLoss, MseSettlesOnTheMeanAndL1OnTheMedian) {
    const auto t = skewedTargets();
    const double mean = t.mean().item<double>(), median = t.median().item<double>();
    EXPECT_NEAR(fittedConstant(t, Loss::L1), median, 0.02 * mean);
    EXPECT_NEAR(fittedConstant(t, Loss::MseL1), mean, 0.02 * mean);
}

}  // namespace
}  // namespace neumip::train
