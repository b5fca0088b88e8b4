// A short training run on the synthetic dataset: validation PSNR rises, the file carries its
// provenance, Ctrl-C + --resume reproduces the uninterrupted run, NaN stops with a checkpoint.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "material/material.h"
#include "synthetic_dataset.h"
#include "train/trainer.h"

namespace neumip::train {
namespace {

std::filesystem::path scratch(const char* name) { return test::scratchFolder(name); }

double mean(const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    return s / double(x.size());
}

TrainOptions smokeOptions(const std::filesystem::path& dir) { return test::shortRunOptions(dir); }

TEST(TrainerCurriculum, BlurDecaysToItsEndAndNeverBlursWithoutAStart) {
    TrainOptions o;
    o.blurStart = 8, o.blurEnd = 1, o.curriculumFraction = 0.25;
    EXPECT_DOUBLE_EQ(blurSigmaAt(o, 0.0), 8.0);
    EXPECT_NEAR(blurSigmaAt(o, 0.125), std::sqrt(8.0), 1e-12) << "exponential: halfway in time, the geometric mean";
    EXPECT_NEAR(blurSigmaAt(o, 0.25), 1.0, 1e-12);
    EXPECT_NEAR(blurSigmaAt(o, 0.9), 1.0, 1e-12) << "held after the curriculum: what T_off is frozen with";
    // A curriculum that never blurs freezes T_off unblurred, not at --blur-end.
    o.blurStart = 0;
    EXPECT_EQ(blurSigmaAt(o, 0.0), 0.0);
    EXPECT_EQ(blurSigmaAt(o, 0.25), 0.0);
    o.blurStart = 8, o.curriculumFraction = 0;
    EXPECT_EQ(blurSigmaAt(o, 0.5), 0.0);
}

TEST(TrainerSmoke, ValidationPsnrRises) {
    const auto dir = scratch("smoke");
    const TrainOptions o = smokeOptions(dir);
    const TrainResult r = train(o);
    ASSERT_EQ(r.stop, StopReason::Completed);
    EXPECT_EQ(r.steps, 400);
    ASSERT_EQ(r.finalPsnr.size(), 4u);
    std::printf("held-out PSNR, mean over levels: %.2f dB before, %.2f dB after\n", mean(r.initialPsnr),
                mean(r.finalPsnr));
    // The random initial model is ~10 dB; 400 steps reach ~30 dB here (docs/training.md). A
    // rise of 12 dB is a 16x smaller error: a broken gradient, lookup or target cannot get it.
    EXPECT_GE(mean(r.finalPsnr) - mean(r.initialPsnr), 12.0);
    for (double p : r.finalPsnr) EXPECT_GT(p, 20.0) << "every level must be learned";

    const Material m = loadMaterial(o.out);
    EXPECT_EQ(m.name, "synthetic");
    ASSERT_TRUE(m.training.is_object());
    EXPECT_EQ(m.training["source"], "sources/synthetic.json");
    EXPECT_EQ(m.training["iterations"], 400);
    ASSERT_EQ(m.training["validation"]["psnr_db"].size(), 4u);
    EXPECT_NEAR(m.training["validation"]["psnr_db"][0].get<double>(), r.finalPsnr[0], 1e-9);
    std::ifstream csv(o.out.string() + ".csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("step,seconds,samples,loss", 0), 0u);
    int rows = 0;
    for (std::string line; std::getline(csv, line);) ++rows;
    EXPECT_GE(rows, 2) << "the initial and the final validation at least";
}

TEST(TrainerSmoke, InterruptAndResumeReproduceTheUninterruptedRun) {
    const auto dir = scratch("resume");
    TrainOptions o = smokeOptions(dir);
    o.iterations = 150;  // the curriculum freeze (step 50) falls before the interruption
    const TrainResult whole = train(o);
    ASSERT_EQ(whole.stop, StopReason::Completed);
    const Material a = loadMaterial(o.out);

    o.out = dir / "resumed.neumip";
    o.interruptAtStep = 80;
    const TrainResult first = train(o);
    ASSERT_EQ(first.stop, StopReason::Interrupted);
    EXPECT_EQ(first.steps, 80);
    EXPECT_NE(first.message.find("--resume"), std::string::npos) << first.message;
    EXPECT_FALSE(std::filesystem::exists(o.out / "material.json")) << "an interrupted run exports nothing";
    o.interruptAtStep = -1;
    o.resume = true;
    const TrainResult second = train(o);
    ASSERT_EQ(second.stop, StopReason::Completed);
    const Material b = loadMaterial(o.out);
    // Same batches (seeded per step), same Adam state, one thread: the same float operations.
    EXPECT_EQ(a.pyramid.levels[0].texels, b.pyramid.levels[0].texels);
    EXPECT_EQ(a.offset->texture.levels[0].texels, b.offset->texture.levels[0].texels);
    EXPECT_EQ(a.decoder.layers[0].weight, b.decoder.layers[0].weight);
}

// The parameter average starts at the curriculum's end (step 50 of 150), is exported instead of
// the last step's values, and survives an interruption in the checkpoint.
TEST(TrainerSmoke, ParameterAverageIsExportedAndResumes) {
    const auto dir = scratch("average");
    TrainOptions o = smokeOptions(dir);
    o.iterations = 150;
    const TrainResult plain = train(o);
    ASSERT_EQ(plain.stop, StopReason::Completed);
    const Material last = loadMaterial(o.out);

    o.averageDecay = 0.9;
    o.out = dir / "averaged.neumip";
    ASSERT_EQ(train(o).stop, StopReason::Completed);
    const Material averaged = loadMaterial(o.out);
    EXPECT_NE(last.decoder.layers[0].weight, averaged.decoder.layers[0].weight) << "the average was not exported";
    EXPECT_EQ(averaged.training["parameter_average"]["decay"], 0.9);
    EXPECT_EQ(averaged.training["parameter_average"]["from_step"], 50);
    // The last step's own error is recorded beside the average's: that of the plain run.
    ASSERT_EQ(averaged.training["parameter_average"]["last_step_psnr_db"].size(), 4u);
    EXPECT_NEAR(averaged.training["parameter_average"]["last_step_psnr_db"][0].get<double>(), plain.finalPsnr[0], 0.05);

    o.out = dir / "averaged_resumed.neumip";
    o.interruptAtStep = 80;
    ASSERT_EQ(train(o).stop, StopReason::Interrupted);
    o.interruptAtStep = -1;
    o.resume = true;
    ASSERT_EQ(train(o).stop, StopReason::Completed);
    const Material resumed = loadMaterial(o.out);
    EXPECT_EQ(averaged.pyramid.levels[0].texels, resumed.pyramid.levels[0].texels);
    EXPECT_EQ(averaged.decoder.layers[0].weight, resumed.decoder.layers[0].weight);
    EXPECT_EQ(resumed.training["parameter_average"]["from_step"], 50);
}

TEST(TrainerSmoke, NonFiniteLossStopsAndKeepsTheLastGoodCheckpoint) {
    const auto dir = scratch("nan");
    TrainOptions o = smokeOptions(dir);
    o.iterations = 60;
    o.checkpointEverySeconds = 0;  // a checkpoint after every good step
    o.nonFiniteAtStep = 30;
    const TrainResult r = train(o);
    ASSERT_EQ(r.stop, StopReason::NonFinite);
    EXPECT_EQ(r.steps, 30);
    EXPECT_NE(r.message.find("step 30"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(o.out.string() + ".ckpt"), std::string::npos) << r.message;
    EXPECT_FALSE(std::filesystem::exists(o.out / "material.json"));
    o.nonFiniteAtStep = -1;
    o.resume = true;
    const TrainResult resumed = train(o);
    EXPECT_EQ(resumed.stop, StopReason::Completed);
    EXPECT_EQ(resumed.steps, 60);
}

}  // namespace
}  // namespace neumip::train
