// Query datasets (docs/dataset-format.md, second kind): what the trainer reads is what the files
// hold, bad files are refused with one line naming the file and the field, and a short run on a
// tiny query dataset learns the material.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "synthetic_dataset.h"
#include "train/batch.h"
#include "train/dataset.h"
#include "train/trainer.h"

namespace neumip::train {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("neumip-query-tests-" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    return dir;
}

fs::path tinyQueryDataset(const std::string& name) {
    test::SyntheticQueryOptions o;
    o.resolution = 8;
    o.levels = 3;
    o.buffers = 2;
    o.validationPairs = 1;
    return test::writeSyntheticQueryDataset(scratch(name), o);
}

void expectRefused(const fs::path& dir, const std::string& part, const fs::path& file) {
    const std::string message = test::trainError(dir);
    EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
    EXPECT_NE(message.find(file.string()), std::string::npos) << "the message names the file: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

TEST(QueryDataset, TargetsAreThePixelsOfTheFiles) {
    const fs::path dir = tinyQueryDataset("roundtrip");
    const Dataset d = readDataset(dir);
    ASSERT_EQ(d.kind, DatasetKind::Queries);
    ASSERT_EQ(d.queries.size(), 3u);
    EXPECT_EQ(d.buffers, 2);
    const DatasetTargets t = buildTargets(d, 3, 1);
    ASSERT_TRUE(t.hasQueries());
    EXPECT_EQ(t.train.pairCount(), 0);
    EXPECT_EQ(t.validation.pairCount(), 1);
    for (int s = 0; s < 3; ++s) {
        const Image file = readImage(dir / fmt::format("queries/level{}.exr", s));
        const int N = 8 >> s;
        ASSERT_EQ(t.queries.count(s), int64_t(N) * N * 2) << "level " << s;
        for (int64_t k = 0; k < t.queries.count(s); ++k)
            for (int c = 0; c < kQueryValues; ++c)
                ASSERT_EQ(t.queries.at(s, k)[c], file.pixels[size_t(k) * kQueryValues + c]) << "level " << s;
    }
    // The batch the trainer draws carries those values: uv, directions and targets.
    Batch b(64);
    drawQueryBatch(b, t.queries, 1, 0, LevelSampler(t.queries.levels(), 0.0));
    for (int64_t k = 0; k < b.size(); ++k) {
        const int s = int(b.q.level[k].item<float>());
        bool found = false;
        for (int64_t j = 0; j < t.queries.count(s) && !found; ++j) {
            const float* v = t.queries.at(s, j);
            found = v[0] == b.q.uv[k][0].item<float>() && v[1] == b.q.uv[k][1].item<float>() &&
                    v[4] == b.q.wi[k][2].item<float>() && v[7] == b.q.wo[k][2].item<float>() &&
                    v[10] == b.target[k][2].item<float>();
        }
        EXPECT_TRUE(found) << "batch sample " << k << " is not a sample of level " << s;
    }
}

void editQueryPixel(const fs::path& file, int channel, float value) {
    Image image = readImage(file);
    image.at(1, 2, channel) = value;
    writeImage(file, image);
}

TEST(QueryDataset, DirectionBelowTheSurfaceIsRefused) {
    const fs::path dir = tinyQueryDataset("below");
    editQueryPixel(dir / "queries/level1.exr", 4, -0.2f);
    expectRefused(dir, "wi points below the surface", dir / "queries/level1.exr");
}

TEST(QueryDataset, NaNTargetIsRefused) {
    const fs::path dir = tinyQueryDataset("nan");
    editQueryPixel(dir / "queries/level0.exr", 9, std::nanf(""));
    expectRefused(dir, "channel 9 is NaN", dir / "queries/level0.exr");
}

TEST(QueryDataset, TruncatedFileIsRefused) {
    const fs::path dir = tinyQueryDataset("truncated");
    const fs::path file = dir / "queries/level0.exr";
    fs::resize_file(file, fs::file_size(file) / 2);
    expectRefused(dir, "cannot read the query file", file);
}

TEST(QueryDataset, WrongSizeAndMissingFieldsAreRefused) {
    const fs::path dir = tinyQueryDataset("fields");
    nlohmann::json doc;
    std::ifstream(dir / "dataset.json") >> doc;
    const nlohmann::json good = doc;
    auto withJson = [&](const std::function<void(nlohmann::json&)>& edit, const std::string& part) {
        nlohmann::json j = good;
        edit(j);
        std::ofstream(dir / "dataset.json") << j.dump();
        expectRefused(dir, part, dir / "dataset.json");
    };
    withJson([](auto& j) { j.erase("buffers"); }, "field \"buffers\": missing");
    withJson([](auto& j) { j["queries"][1]["resolution"] = 8; }, "field \"queries[1].resolution\"");
    withJson([](auto& j) { j["queries"].erase(2); }, "one file per level");
    withJson([](auto& j) { j["kind"] = "rays"; }, "\"kind\"");
    withJson([](auto& j) { j["mirror_buffers"] = 2; }, "field \"mirror_buffers\": must be an integer 0 .. 1");
    withJson([](auto& j) { j["grazing_buffers"] = 1, j["mirror_buffers"] = 1; }, "field \"mirror_buffers\": must be an integer 0 .. 0");
    std::ofstream(dir / "dataset.json") << good.dump();
    // A file of the wrong height: 3 buffers where the index says 2.
    Image wrong(8, 24, kQueryValues, 0.5f);
    wrong.channelNames.assign(kQueryChannelNames.begin(), kQueryChannelNames.end());
    writeImage(dir / "queries/level0.exr", wrong);
    expectRefused(dir, "2 buffers needs 8x16", dir / "queries/level0.exr");
    // Channels in another order (the writer's default names) are refused, not misread.
    Image unnamed(8, 16, kQueryValues, 0.5f);
    writeImage(dir / "queries/level0.exr", unnamed);
    expectRefused(dir, "channel 0 is named", dir / "queries/level0.exr");
}

// Mirror-sampled buffers are read like the others; the train / held-out gap is measured on the
// uniform ones, which lead every level.
TEST(QueryDataset, MirrorBuffersAreTrainedButNotMeasured) {
    const fs::path dir = tinyQueryDataset("mirror");
    nlohmann::json doc;
    std::ifstream(dir / "dataset.json") >> doc;
    doc["mirror_buffers"] = 1;
    std::ofstream(dir / "dataset.json") << doc.dump();
    const Dataset d = readDataset(dir);
    EXPECT_EQ(d.nonUniformBuffers, 1);
    const DatasetTargets t = buildTargets(d, 3, 1);
    for (int s = 0; s < 3; ++s) {
        EXPECT_EQ(t.queries.count(s), 2 * (8 >> s) * (8 >> s));
        EXPECT_EQ(t.queries.uniformCount(s), (8 >> s) * (8 >> s));
    }
}

TEST(QueryDataset, ShortRunLearnsTheMaterial) {
    const fs::path dir = scratch("learn");
    test::SyntheticQueryOptions q;  // 32², 3 levels, 8 buffers: 8 direction pairs per texel and level
    TrainOptions o;
    o.dataset = test::writeSyntheticQueryDataset(dir / "dataset", q);
    o.out = dir / "synthetic.neumip";
    o.model.levels = 3;
    o.model.offsetLevels = 3;
    o.model.decoderLayout.cosineFactored = true;
    o.loss = Loss::Log;
    o.iterations = 400;
    o.batch = 4096;
    o.quiet = true;
    o.validationSamplesPerLevel = 2048;
    const TrainResult r = train(o);
    ASSERT_EQ(r.stop, StopReason::Completed);
    // Same budget as TrainerSmoke.ValidationPsnrRises on the image kind (which reaches ~30 dB):
    // held out, every level above 24 dB, a 16x smaller error than where the random model starts.
    for (size_t s = 0; s < r.finalPsnr.size(); ++s) {
        std::printf("level %zu: %.2f dB (from %.2f)\n", s, r.finalPsnr[s], r.initialPsnr[s]);
        EXPECT_GT(r.finalPsnr[s], 24.0) << "level " << s;
        EXPECT_GT(r.finalPsnr[s] - r.initialPsnr[s], 12.0) << "level " << s;
    }
}

// Held-out buffers (version 3): read and checked like the training files, kept apart from them.
fs::path tinyHeldOutDataset(const std::string& name) {
    test::SyntheticQueryOptions o;
    o.resolution = 8;
    o.levels = 3;
    o.buffers = 2;
    o.heldOutBuffers = 2;
    o.validationPairs = 1;
    return test::writeSyntheticQueryDataset(scratch(name), o);
}

TEST(QueryDataset, HeldOutQueriesAreThePixelsOfTheirFiles) {
    const fs::path dir = tinyHeldOutDataset("held_out");
    const Dataset d = readDataset(dir);
    EXPECT_EQ(d.heldOutBuffers, 2);
    ASSERT_EQ(d.heldOutQueries.size(), 3u);
    const DatasetTargets t = buildTargets(d, 3, 1);
    ASSERT_TRUE(t.hasHeldOutQueries());
    for (int s = 0; s < 3; ++s) {
        const Image file = readImage(dir / fmt::format("queries/held_out_level{}.exr", s));
        const int N = 8 >> s;
        ASSERT_EQ(t.heldOutQueries.count(s), int64_t(N) * N * 2) << "level " << s;
        EXPECT_EQ(t.heldOutQueries.uniformCount(s), t.heldOutQueries.count(s));
        EXPECT_EQ(t.queries.count(s), int64_t(N) * N * 2) << "the training queries stay as they were";
        for (int64_t k = 0; k < t.heldOutQueries.count(s); ++k)
            for (int c = 0; c < kQueryValues; ++c)
                ASSERT_EQ(t.heldOutQueries.at(s, k)[c], file.pixels[size_t(k) * kQueryValues + c]) << "level " << s;
    }
}

TEST(QueryDataset, BadHeldOutQueriesAreRefused) {
    const fs::path dir = tinyHeldOutDataset("held_out_bad");
    const fs::path file = dir / "queries/held_out_level2.exr";
    const Image good = readImage(file);
    editQueryPixel(file, 9, std::nanf(""));
    expectRefused(dir, "channel 9 is NaN", file);
    writeImage(file, good);
    fs::resize_file(file, fs::file_size(file) / 2);
    expectRefused(dir, "cannot read the query file", file);
    writeImage(file, good);
    nlohmann::json doc;
    std::ifstream(dir / "dataset.json") >> doc;
    const nlohmann::json v3 = doc;
    doc["version"] = 2;
    std::ofstream(dir / "dataset.json") << doc.dump();
    expectRefused(dir, "field \"held_out_buffers\": needs version 3", dir / "dataset.json");
    doc = v3;
    doc["held_out_queries"].erase(1);
    std::ofstream(dir / "dataset.json") << doc.dump();
    expectRefused(dir, "field \"held_out_queries\": must list one file per level", dir / "dataset.json");
}

// A short run on a query dataset with held-out buffers records their PSNR beside the training
// samples' (the train / held-out gap on one distribution), and --evaluate measures the exported
// file to the same numbers.
TEST(QueryDataset, HeldOutQueriesMeasureTheGapAndEvaluateAgrees) {
    const fs::path dir = scratch("held_out_run");
    test::SyntheticQueryOptions q;
    q.heldOutBuffers = 4;
    TrainOptions o;
    o.dataset = test::writeSyntheticQueryDataset(dir / "dataset", q);
    o.out = dir / "synthetic.neumip";
    o.model.levels = 3;
    o.model.offsetLevels = 3;
    o.iterations = 300;
    o.batch = 4096;
    o.quiet = true;
    o.validationSamplesPerLevel = 2048;
    ASSERT_EQ(train(o).stop, StopReason::Completed);
    nlohmann::json doc;
    std::ifstream(o.out / "material.json") >> doc;
    const nlohmann::json& v = doc["training"]["validation"];
    ASSERT_TRUE(v.contains("held_out_queries"));
    EXPECT_EQ(v["held_out_queries"]["buffers"], 4);
    const auto heldOut = v["held_out_queries"]["psnr_db"].get<std::vector<double>>();
    const auto train = v["train_psnr_db"].get<std::vector<double>>();
    ASSERT_EQ(heldOut.size(), 3u);
    // 8 buffers of 32² at level 0 are about one query per latent value, so the model fits its
    // training queries better than new ones (2-3 dB here): the held-out queries must show that
    // gap, and still be learned.
    for (int s = 0; s < 3; ++s) {
        std::printf("level %d: train %.2f dB, held-out queries %.2f dB\n", s, train[s], heldOut[s]);
        EXPECT_GT(heldOut[s], 24.0) << "level " << s;
        EXPECT_GT(train[s], heldOut[s]) << "level " << s;
    }
    const nlohmann::json again = evaluate(o.dataset, o.out, 1);
    for (const char* key : {"psnr_db", "train_psnr_db"})
        for (int s = 0; s < 3; ++s) EXPECT_DOUBLE_EQ(again[key][s].get<double>(), v[key][s].get<double>()) << key;
    for (int s = 0; s < 3; ++s)
        EXPECT_DOUBLE_EQ(again["held_out_queries"]["psnr_db"][s].get<double>(), heldOut[s]);
    // Control: held-out files that are the training files measure exactly the training PSNR.
    nlohmann::json index;
    std::ifstream(o.dataset / "dataset.json") >> index;
    index["held_out_buffers"] = q.buffers;
    for (int s = 0; s < 3; ++s) fs::copy_file(o.dataset / fmt::format("queries/level{}.exr", s),
                                              o.dataset / fmt::format("queries/held_out_level{}.exr", s),
                                              fs::copy_options::overwrite_existing);
    std::ofstream(o.dataset / "dataset.json") << index.dump();
    const nlohmann::json same = evaluate(o.dataset, o.out, 1);
    for (int s = 0; s < 3; ++s)
        EXPECT_DOUBLE_EQ(same["held_out_queries"]["psnr_db"][s].get<double>(), train[s]) << "level " << s;
}

}  // namespace
}  // namespace neumip::train
