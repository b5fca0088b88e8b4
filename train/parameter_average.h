#pragma once
// An exponential moving average of the model's parameters over the steps after the curriculum
// (Polyak averaging): the exported material takes the average instead of the last step's
// values, which carry the noise of the last few thousand batches (docs/training.md, "Parameter
// average"). Off unless a decay is given.
#include <string>
#include <vector>

#include <torch/torch.h>

namespace neumip::train {

class ParameterAverage {
public:
    // decay β in [0, 1): average ← β average + (1 − β) parameter each step; 0 disables it.
    explicit ParameterAverage(double decay) : decay_(decay) {}
    bool enabled() const { return decay_ > 0; }
    bool started() const { return !average_.empty(); }

    // The first call copies the parameters, later calls blend them in.
    void update(const std::vector<torch::Tensor>& parameters);
    // Writes the average into the parameters (the export); a no-op before the first update.
    void copyInto(const std::vector<torch::Tensor>& parameters) const;

    // For checkpoints: the averaged tensors, in the order of the parameters given to update().
    const std::vector<torch::Tensor>& tensors() const { return average_; }
    void restore(std::vector<torch::Tensor> tensors) { average_ = std::move(tensors); }

private:
    double decay_;
    std::vector<torch::Tensor> average_;
};

}  // namespace neumip::train
