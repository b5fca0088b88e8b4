#pragma once
// The trilinear lookup of a latent pyramid (NEUMIP.md §3) as a differentiable torch operation.
// Each level is a texel-major tensor [N_s * N_s, c] (row j = v-up texel row, like
// neumip::Texture), looked up with GL_REPEAT at texel centres (i + 0.5) / N_s, bilinear per level
// and linear between floor(l) and ceil(l). Written as plain loops with a hand-made backward: the
// gradient is a scatter-add of 8 taps per sample, which torch's generic index ops make tens of
// times slower (docs/training.md).
#include <torch/torch.h>

namespace neumip::train {

// levels: the L textures; uv [B, 2] (texture periods); level [B] in [0, L - 1].
// Returns [B, c]. Differentiable with respect to every level texture and to uv.
torch::Tensor trilinearLookup(const std::vector<torch::Tensor>& levels, const torch::Tensor& uv,
                              const torch::Tensor& level);

}  // namespace neumip::train
