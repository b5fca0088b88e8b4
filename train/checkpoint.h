#pragma once
// Checkpoints of a training run: every parameter, the Adam state and where the run stands, so
// --resume continues exactly (the batch of step k is drawn from a stream seeded by (seed, k)).
#include <filesystem>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "train/model.h"

namespace neumip::train {

struct CheckpointState {
    int64_t step = 0;        // steps done
    double seconds = 0;      // training time so far
    bool offsetFrozen = false;
    int64_t offsetFrozenAtStep = -1;
    bool pyramidBlurBaked = false;
    std::string config;      // the run's shape and schedule; --resume refuses a different one
    std::vector<torch::Tensor> average;  // ParameterAverage::tensors(); empty when not started
    int64_t averageFromStep = -1;
};

// Writes to a temporary file and renames it, so a checkpoint on disk is always complete.
void saveCheckpoint(const std::filesystem::path& file, NeuMipModel& model, torch::optim::Adam& optimizer,
                    const CheckpointState& state);
// Throws when the checkpoint's config differs from `expectedConfig` (a different run).
CheckpointState loadCheckpoint(const std::filesystem::path& file, NeuMipModel& model, torch::optim::Adam& optimizer,
                               const std::string& expectedConfig);

}  // namespace neumip::train
