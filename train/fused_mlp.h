#pragma once
// The networks F_off and F (NEUMIP.md §4-5) as one differentiable operation: dense layers with
// ReLU between them and none after the last, the layout torch::nn::Linear stores (weight
// [out, in], bias [out]). Forward and backward are hand-written loops over 8-sample blocks
// whose accumulators stay in vector registers, with the bias, the ReLU and its backward mask
// folded into the products. torch's Linear + ReLU spend most of a step in separate passes
// over the activations (threshold_backward alone ~0.8 ms per layer at batch 2^14) and in
// general matrix products that are slow at widths of 16-32 (docs/training.md, "Speed").
#include <vector>

#include <torch/torch.h>

namespace neumip::train {

// x [B, in] float; weights[k] [out_k, in_k], biases[k] [out_k], in_{k+1} = out_k. Returns
// [B, out_last]. Differentiable with respect to x, every weight and every bias.
torch::Tensor fusedMlp(const torch::Tensor& x, const std::vector<torch::Tensor>& weights,
                       const std::vector<torch::Tensor>& biases);

}  // namespace neumip::train
