#pragma once
// An exponential moving average of the model's parameters over the steps after the curriculum
// (Polyak averaging): the exported material takes the average instead of the last step's
// values, which carry the noise of the last few thousand batches (docs/training.md, "Parameter
// average"). Off unless a decay is given.
#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace neumip::train {

class ParameterAverage {
public:
    // decay β in [0, 1): average ← β average + (1 − β) parameter each step; 0 disables it.
    explicit ParameterAverage(double decay) : decay_(decay) {}
    bool enabled() const { return decay_ > 0; }
    bool started() const { return !average_.empty(); }

    // The first call copies the parameters (and remembers its step), later calls blend them in.
    void update(const std::vector<torch::Tensor>& parameters, int64_t step);
    // Writes the average into the parameters (the export); a no-op before the first update.
    void copyInto(const std::vector<torch::Tensor>& parameters) const;

    // The step of the first update; -1 before it.
    int64_t fromStep() const { return fromStep_; }

    // For checkpoints: the averaged tensors, in the order of the parameters given to update().
    const std::vector<torch::Tensor>& tensors() const { return average_; }
    void restore(std::vector<torch::Tensor> tensors, int64_t fromStep) {
        average_ = std::move(tensors);
        fromStep_ = fromStep;
    }

private:
    double decay_;
    std::vector<torch::Tensor> average_;
    int64_t fromStep_ = -1;
};

}  // namespace neumip::train
