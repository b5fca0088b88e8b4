// Bad datasets give an error that names the file and what is wrong.
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "synthetic_dataset.h"
#include "train/dataset.h"
#include "train/trainer.h"

namespace neumip::train {
namespace {

std::filesystem::path freshDataset(const char* name) {
    auto dir = std::filesystem::temp_directory_path() / "neumip-train-tests" / "datasets" / name;
    test::SyntheticDatasetOptions o;
    o.resolution = 8;
    o.trainPairs = 3;
    o.validationPairs = 1;
    return test::writeSyntheticDataset(dir, o);
}

void editJson(const std::filesystem::path& dir, const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json doc;
    std::ifstream(dir / "dataset.json") >> doc;
    edit(doc);
    std::ofstream(dir / "dataset.json") << doc.dump();
}

void expectError(const std::string& message, const std::string& part, const std::filesystem::path& file) {
    EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
    EXPECT_NE(message.find(file.string()), std::string::npos) << "the message names the file: " << message;
}

TEST(TrainerDataset, GoodDatasetTrains) { EXPECT_EQ(test::trainError(freshDataset("good")), ""); }

TEST(TrainerDataset, MissingFolder) {
    const auto dir = std::filesystem::temp_directory_path() / "neumip-train-tests" / "no-such-dataset";
    expectError(test::trainError(dir), "not found", dir / "dataset.json");
}

TEST(TrainerDataset, CorruptJson) {
    const auto dir = freshDataset("corrupt");
    std::ofstream(dir / "dataset.json") << "{\"format\": \"neumip-dataset\", \"pairs\": [";
    expectError(test::trainError(dir), "not valid JSON", dir / "dataset.json");
}

TEST(TrainerDataset, WrongFormat) {
    const auto dir = freshDataset("format");
    editJson(dir, [](auto& d) { d["format"] = "neumip-material"; });
    expectError(test::trainError(dir), "\"format\"", dir / "dataset.json");
}

TEST(TrainerDataset, EmptyDataset) {
    const auto dir = freshDataset("empty");
    editJson(dir, [](auto& d) { d["pairs"] = nlohmann::json::array(); });
    expectError(test::trainError(dir), "empty", dir / "dataset.json");
}

TEST(TrainerDataset, NoValidationPairs) {
    const auto dir = freshDataset("novalidation");
    editJson(dir, [](auto& d) {
        for (auto& p : d["pairs"]) p["split"] = "train";
    });
    expectError(test::trainError(dir), "validation", dir / "dataset.json");
}

TEST(TrainerDataset, MissingKey) {
    const auto dir = freshDataset("nowo");
    editJson(dir, [](auto& d) { d["pairs"][2].erase("wo"); });
    expectError(test::trainError(dir), "field \"pairs[2].wo\": missing", dir / "dataset.json");
}

TEST(TrainerDataset, UnknownKeysAreRefusedWrittenKeysAccepted) {
    const auto dir = freshDataset("keys");
    // Every key reference/dataset.cpp writes for the image kind is accepted.
    editJson(dir, [](auto& d) {
        d["sampler"] = "sobol";
        d["height_scale"] = 0.1;
    });
    EXPECT_EQ(test::trainError(dir), "");
    std::filesystem::remove_all(dir.parent_path() / "keys.neumip");  // what that run wrote
    editJson(dir, [](auto& d) { d["pairs"][1]["spilt"] = "train"; });
    expectError(test::trainError(dir), "field \"pairs[1].spilt\": unknown key", dir / "dataset.json");
    editJson(dir, [](auto& d) {
        d["pairs"][1].erase("spilt");
        d["bufers"] = 2;
    });
    expectError(test::trainError(dir), "field \"bufers\": unknown key", dir / "dataset.json");
}

TEST(TrainerDataset, DirectionBelowTheSurface) {
    const auto dir = freshDataset("below");
    editJson(dir, [](auto& d) { d["pairs"][0]["wi"] = {0.0, 0.6, -0.8}; });
    expectError(test::trainError(dir), "below the surface", dir / "dataset.json");
}

TEST(TrainerDataset, NotAUnitVector) {
    const auto dir = freshDataset("unit");
    editJson(dir, [](auto& d) { d["pairs"][1]["wo"] = {0.0, 0.0, 2.0}; });
    expectError(test::trainError(dir), "unit vector", dir / "dataset.json");
}

TEST(TrainerDataset, ResolutionNotAPowerOfTwo) {
    const auto dir = freshDataset("pow2");
    editJson(dir, [](auto& d) { d["resolution"] = 12; });
    expectError(test::trainError(dir), "power of two", dir / "dataset.json");
}

TEST(TrainerDataset, ImagesDisagreeWithTheResolution) {
    const auto dir = freshDataset("size");
    editJson(dir, [](auto& d) { d["resolution"] = 16; });
    expectError(test::trainError(dir), "the dataset's resolution is 16", dir / "images");
}

TEST(TrainerDataset, MissingImage) {
    const auto dir = freshDataset("noimage");
    std::filesystem::remove(dir / "images" / "0001.exr");
    expectError(test::trainError(dir), "0001.exr", dir / "images");
}

TEST(TrainerDataset, NaNInAnImage) {
    const auto dir = freshDataset("nan");
    Image image = readImage(dir / "images" / "0002.exr");
    image.at(3, 4, 1) = std::numeric_limits<float>::quiet_NaN();
    writeImage(dir / "images" / "0002.exr", image);
    expectError(test::trainError(dir), "NaN", dir / "images" / "0002.exr");
}

TEST(TrainerDataset, ResolutionDisagreesWithTheOptions) {
    const auto dir = freshDataset("optres");
    expectError(test::trainError(dir, [](TrainOptions& o) { o.requiredResolution = 256; }), "--resolution 256",
                dir / "dataset.json");
}

TEST(TrainerDataset, BaseRadiusDisagreesWithTheOptions) {
    const auto dir = freshDataset("optsigma");
    expectError(test::trainError(dir, [](TrainOptions& o) { o.requiredBaseRadius = 1.0f; }), "--base-radius 1",
                dir / "dataset.json");
}

TEST(TrainerDataset, TooManyLevelsForTheResolution) {
    const auto dir = freshDataset("levels");
    expectError(test::trainError(dir, [](TrainOptions& o) { o.model.levels = 5; }), "--levels 5", dir / "dataset.json");
}

}  // namespace
}  // namespace neumip::train
