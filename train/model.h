#pragma once
// The NeuMIP model as torch parameters (NEUMIP.md §3-5): latent pyramid (each level its own
// tensor), optional neural offset (texture T_off level 0 + network F_off) and decoder F with the
// yuv_exp_shadow head. Converts to and from neumip::Material for export and for tests.
#include <torch/torch.h>

#include "material/material.h"
#include "train/latent_blur.h"
#include "train/options.h"

namespace neumip::train {

// A batch of queries: uv [B, 2] (un-offset, periods), level [B] = pyramidLevel(σ, σ0, L),
// wi [B, 3] and wo [B, 3] (wo.z is needed by H, wi.z by a factored-out cosine and the half vector).
struct QueryBatch {
    torch::Tensor uv, level, wi, wo;
};

class NeuMipModel : public torch::nn::Module {
public:
    explicit NeuMipModel(const ModelOptions& options, uint64_t seed = 1, double initStddev = 0.1);

    // Linear RGB [B, 3]. Queries with wi.z <= 0 or wo.z <= 0 are not expected here (the trainer
    // never draws them; evaluate() returns 0 for them).
    // `nonNegative` false leaves out the head's final max(0, ·) (the log loss trains through it:
    // a prediction below 0 would otherwise get no gradient and stay there).
    torch::Tensor forward(const QueryBatch& q, bool nonNegative = true);

    // The offset texture as the networks see it: level 0 (blurred by the curriculum while
    // offsetBlurSigma > 0), coarser levels 2x2 box averages, L_off levels in all.
    std::vector<torch::Tensor> offsetLevels();

    // Curriculum: σ in level-0 texels of the periodic Gaussian applied to T_off level 0 (0 = none).
    double offsetBlurSigma = 0.0;
    // Curriculum on the pyramid (the NeuMIP authors' latent smoothing): level s is seen through a
    // periodic Gaussian of σ / 2^s of its own texels (skipped below a third of a texel; 0 = none).
    double pyramidBlurSigma = 0.0;
    // The latent textures (pyramid levels and T_off) and the networks' weights, for optimiser
    // groups with their own learning rates.
    std::vector<torch::Tensor> latentParameters();
    std::vector<torch::Tensor> networkParameters();
    // Starts the latents from per-texel features of the mesostructure (`chain`: level 0 at the
    // model's resolution and its box-filtered MIP levels, e.g. neumip-reference features). Each
    // feature channel is standardised by its level-0 mean and deviation (scaled to `scale`) and
    // copied into the same channel of every pyramid level and of T_off; a channel whose deviation
    // is under 0.01 (constant within noise: copper's albedo), or beyond the features' count, keeps its initialisation. Throws on a chain that
    // does not fit the model or holds a non-finite value, naming `what`.
    void startFromFeatures(const std::vector<Texture>& chain, double scale, const std::string& what);
    // Bakes the current blur into T_off and stops training it.
    void freezeOffsetTexture();
    // Bakes the pyramid blur of σ (as pyramidBlurSigma) into the levels and sets pyramidBlurSigma
    // to 0: the output is then what it was with that blur, where the curriculum ends.
    void bakePyramidBlur(double sigma);
    bool offsetFrozen() const { return frozen_; }
    void setOffsetFrozen(bool frozen);

    const ModelOptions& options() const { return options_; }
    std::vector<torch::Tensor>& pyramid() { return pyramid_; }
    torch::Tensor& offsetTexture() { return offsetTexture_; }
    torch::nn::Sequential& offsetNetwork() { return offsetNetwork_; }
    torch::nn::Sequential& decoder() { return decoder_; }

    // Export: material with the given name and σ0; T_off levels 1+ by buildMipChain.
    Material toMaterial(const std::string& name, float baseRadius);
    // Copies weights and latents from a material of the same shape (throws otherwise). The
    // material's offset levels are used as stored (the model stops deriving them), so the
    // forward pass is that of the material exactly.
    void loadFrom(const Material& material);

private:
    // The offset march (material.json offset.march): u' and r = -t at the view ray's hit.
    std::pair<torch::Tensor, torch::Tensor> marchOffset(const std::vector<torch::Tensor>& offsetTexture, const torch::Tensor& uv,
                                                        const torch::Tensor& level, const torch::Tensor& woxy,
                                                        const torch::Tensor& direction);
    // The pyramid levels blurred by σ = blurSigma / 2^s on level s (the curriculum's blur; 0: as they are).
    std::vector<torch::Tensor> pyramidLevels(double blurSigma);

    ModelOptions options_;
    std::vector<torch::Tensor> pyramid_;  // level s: [N_s * N_s, c], texel-major, rows v-up
    torch::Tensor offsetTexture_;         // [R * R, c_off] level 0
    torch::nn::Sequential offsetNetwork_{nullptr}, decoder_{nullptr};
    bool frozen_ = false;
    std::vector<torch::Tensor> storedOffsetLevels_;  // set by loadFrom
    std::vector<torch::Tensor> frozenOffsetLevels_;  // offsetLevels() of the frozen T_off at frozenOffsetVersion_
    uint32_t frozenOffsetVersion_ = 0;
};

// The yuv_exp_shadow head of NEUMIP.md §5 with the boundedExp guard of docs/conventions.md.
torch::Tensor yuvExpShadow(const torch::Tensor& y, bool nonNegative = true);

}  // namespace neumip::train
