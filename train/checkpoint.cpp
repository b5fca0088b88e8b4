#include "train/checkpoint.h"

#include <fmt/format.h>

namespace neumip::train {

void saveCheckpoint(const std::filesystem::path& file, NeuMipModel& model, torch::optim::Adam& optimizer,
                    const CheckpointState& state) {
    torch::serialize::OutputArchive archive;
    for (const auto& p : model.named_parameters(true)) archive.write("param." + p.key(), p.value().detach());
    torch::serialize::OutputArchive adam;
    optimizer.save(adam);
    archive.write("optimizer", adam);
    archive.write("step", torch::tensor(state.step, torch::kInt64));
    archive.write("seconds", torch::tensor(state.seconds, torch::kFloat64));
    archive.write("offset_frozen", torch::tensor(int64_t(state.offsetFrozen), torch::kInt64));
    archive.write("offset_frozen_at_step", torch::tensor(state.offsetFrozenAtStep, torch::kInt64));
    archive.write("pyramid_blur_baked", torch::tensor(int64_t(state.pyramidBlurBaked), torch::kInt64));
    archive.write("config", c10::IValue(state.config));
    archive.write("average_count", torch::tensor(int64_t(state.average.size()), torch::kInt64));
    for (size_t k = 0; k < state.average.size(); ++k) archive.write("average." + std::to_string(k), state.average[k]);
    archive.write("average_from_step", torch::tensor(state.averageFromStep, torch::kInt64));
    if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
    const auto temporary = std::filesystem::path(file.string() + ".tmp");
    archive.save_to(temporary.string());
    std::filesystem::rename(temporary, file);
}

CheckpointState loadCheckpoint(const std::filesystem::path& file, NeuMipModel& model, torch::optim::Adam& optimizer,
                               const std::string& expectedConfig) {
    if (!std::filesystem::exists(file))
        throw std::runtime_error(fmt::format("{}: no checkpoint to resume from", file.string()));
    torch::serialize::InputArchive archive;
    archive.load_from(file.string());
    CheckpointState state;
    c10::IValue config;
    archive.read("config", config);
    state.config = config.toStringRef();
    if (state.config != expectedConfig)
        throw std::runtime_error(fmt::format(
            "{}: checkpoint of a different run (sizes, dataset or schedule differ); it has\n  {}\nthis run is\n  {}",
            file.string(), state.config, expectedConfig));
    // A fresh tensor per read: reading into a tensor loaded before would try to resize its storage.
    auto read = [&](const std::string& key) {
        torch::Tensor t;
        archive.read(key, t);
        return t;
    };
    state.step = read("step").item<int64_t>();
    state.seconds = read("seconds").item<double>();
    state.offsetFrozen = read("offset_frozen").item<int64_t>() != 0;
    state.offsetFrozenAtStep = read("offset_frozen_at_step").item<int64_t>();
    // Checkpoints written before the bake existed never baked.
    torch::Tensor baked;
    if (archive.try_read("pyramid_blur_baked", baked)) state.pyramidBlurBaked = baked.item<int64_t>() != 0;
    // Checkpoints written before the parameter average existed have no count: none started.
    torch::Tensor averageCount;
    if (archive.try_read("average_count", averageCount))
        for (int64_t k = 0; k < averageCount.item<int64_t>(); ++k) state.average.push_back(read("average." + std::to_string(k)));
    torch::Tensor averageFrom;
    if (archive.try_read("average_from_step", averageFrom)) state.averageFromStep = averageFrom.item<int64_t>();
    torch::NoGradGuard guard;
    for (auto& p : model.named_parameters(true)) p.value().copy_(read("param." + p.key()));
    torch::serialize::InputArchive adam;
    archive.read("optimizer", adam);
    optimizer.load(adam);
    return state;
}

}  // namespace neumip::train
