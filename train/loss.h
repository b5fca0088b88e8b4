#pragma once
// The training losses (train/options.h's Loss), on predictions and targets of the same shape.
#include <torch/torch.h>

#include "train/options.h"

namespace neumip::train {

torch::Tensor trainingLoss(const torch::Tensor& prediction, const torch::Tensor& target, Loss loss,
                           double logKnee = 1.0);

// Whether the loss is applied to the decoder head without its max(0, ·).
bool usesSignedHead(Loss loss);

}  // namespace neumip::train
