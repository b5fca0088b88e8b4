// Data-parallel training (WorkerGroup): the forked worker averages gradients with rank 0 to the
// same bits, two workers train what one process trains, an interrupted two-worker run resumes to
// the uninterrupted one's bits, and a lost worker leaves rank 0 training alone to the end.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "material/material.h"
#include "synthetic_dataset.h"
#include "train/trainer.h"
#include "train/workers.h"

namespace neumip::train {
namespace {

std::filesystem::path scratch(const char* name) { return test::scratchFolder(name); }

// Each rank sets its own gradients; both must end with the mean, bit for bit. The worker's
// result comes back through parametersAgree: it copies its averaged gradients into its
// parameters, as rank 0 does, so any difference in what the two averaged shows there.
TEST(WorkerGroup, AveragesGradientsAndLossesAcrossProcesses) {
    torch::Tensor a = torch::zeros({5}).requires_grad_(), b = torch::zeros({3}).requires_grad_(),
                  frozen = torch::zeros({2});
    WorkerGroup group(2, {a, b, frozen});
    torch::NoGradGuard noGrad;
    ASSERT_EQ(group.size(), 2);
    const float r = float(group.rank() + 1);
    a.mutable_grad() = torch::tensor({1.0f, 2.0f, 3.0f, 4.0f, 5.0f}) * r;
    if (group.rank() == 1) b.mutable_grad() = torch::tensor({2.0f, 4.0f, 6.0f});  // rank 0's is undefined: zero
    EXPECT_EQ(group.shareEnd(10), group.rank() == 0 ? 5 : 10);

    const double loss = group.averageGradients(r);
    a.copy_(a.grad());
    b.copy_(b.grad());
    const bool agree = group.parametersAgree();
    const bool frozenStaysUndefined = !frozen.grad().defined();
    if (group.rank() > 0) group.exitWorker(0);

    EXPECT_TRUE(agree) << "the worker averaged to other values";
    EXPECT_EQ(loss, 1.5);
    EXPECT_TRUE(torch::equal(a, torch::tensor({1.5f, 3.0f, 4.5f, 6.0f, 7.5f})));
    EXPECT_TRUE(torch::equal(b, torch::tensor({1.0f, 2.0f, 3.0f})));
    EXPECT_TRUE(frozenStaysUndefined) << "no rank had a gradient: Adam must not step it";
}

TEST(WorkerGroup, ANonFiniteLossOnOneRankReachesEveryRank) {
    torch::Tensor a = torch::zeros({4}).requires_grad_();
    WorkerGroup group(2, {a});
    torch::NoGradGuard noGrad;
    a.mutable_grad() = torch::ones({4});
    const double loss = group.averageGradients(group.rank() == 1 ? double(NAN) : 1.0);
    a.fill_(std::isnan(loss) ? 1.0f : 0.0f);  // the worker's verdict, compared below
    const bool agree = group.parametersAgree();
    if (group.rank() > 0) group.exitWorker(0);
    EXPECT_TRUE(std::isnan(loss));
    EXPECT_TRUE(agree) << "the worker did not see the NaN";
}

TrainOptions workerOptions(const std::filesystem::path& dir) {
    TrainOptions o = test::shortRunOptions(dir);
    o.out = dir / "one.neumip";
    o.iterations = 150;  // the curriculum freezes the offset texture at step 50
    return o;
}

// Two workers draw the halves of the batch one process draws and average their gradients: the
// same steps up to float rounding (the mean of two half means is not the mean's rounding). That
// rounding moved no level by more than 0.01 dB over 150 steps; one process on half the batch
// (what a worker training on its own share alone would be) lands 0.5-1.2 dB lower at every
// level, so 0.1 dB tells the two apart. The exact average itself is the WorkerGroup tests'.
TEST(TrainerWorkers, TwoWorkersTrainWhatOneProcessTrains) {
    const auto dir = scratch("workers");
    TrainOptions o = workerOptions(dir);
    const TrainResult one = train(o);
    ASSERT_EQ(one.stop, StopReason::Completed);
    o.out = dir / "two.neumip";
    o.workers = 2;
    const TrainResult two = train(o);
    ASSERT_EQ(two.stop, StopReason::Completed);
    EXPECT_EQ(two.steps, 150);
    ASSERT_EQ(two.finalPsnr.size(), one.finalPsnr.size());
    for (size_t s = 0; s < one.finalPsnr.size(); ++s) {
        std::printf("level %zu: one process %.3f dB, two workers %.3f dB\n", s, one.finalPsnr[s], two.finalPsnr[s]);
        EXPECT_NEAR(two.finalPsnr[s], one.finalPsnr[s], 0.1) << "level " << s;
    }
    const Material m = loadMaterial(o.out);
    EXPECT_EQ(m.training["workers"], 2);
    EXPECT_FALSE(m.training.contains("workers_lost"));
}

// The workers split each step the same way every time, so an interruption and --resume give the
// uninterrupted two-worker run's bits.
TEST(TrainerWorkers, InterruptAndResumeWithTwoWorkersReproduceTheRun) {
    const auto dir = scratch("workers-resume");
    TrainOptions o = workerOptions(dir);
    o.workers = 2;
    o.iterations = 100;
    ASSERT_EQ(train(o).stop, StopReason::Completed);
    const Material whole = loadMaterial(o.out);
    o.out = dir / "resumed.neumip";
    o.interruptAtStep = 70;
    ASSERT_EQ(train(o).stop, StopReason::Interrupted);
    o.interruptAtStep = -1;
    o.resume = true;
    ASSERT_EQ(train(o).stop, StopReason::Completed);
    const Material resumed = loadMaterial(o.out);
    EXPECT_EQ(whole.pyramid.levels[0].texels, resumed.pyramid.levels[0].texels);
    EXPECT_EQ(whole.decoder.layers[0].weight, resumed.decoder.layers[0].weight);
}

// A worker that dies mid-run (here it exits at step 60) costs nothing but speed: rank 0 notices
// at the next exchange, trains on alone over the whole batch, and says so in the provenance.
TEST(TrainerWorkers, ALostWorkerLeavesRankZeroTrainingAlone) {
    const auto dir = scratch("workers-lost");
    TrainOptions o = workerOptions(dir);
    o.workers = 2;
    o.loseWorkerAtStep = 60;
    const TrainResult r = train(o);
    ASSERT_EQ(r.stop, StopReason::Completed);
    EXPECT_EQ(r.steps, 150);
    for (double p : r.finalPsnr) EXPECT_GT(p, 20.0) << "every level must still be learned";
    const Material m = loadMaterial(o.out);
    ASSERT_TRUE(m.training.contains("workers_lost"));
    EXPECT_EQ(m.training["workers_lost"]["at_step"], 60);
    EXPECT_NE(m.training["workers_lost"]["message"].get<std::string>().find("exited with status 1"), std::string::npos);
}

}  // namespace
}  // namespace neumip::train
