#include "train/model.h"
#include "train/texture_lookup.h"
#include "train/fused_mlp.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include "imaging/periodic_blur.h"

namespace neumip::train {
namespace {

torch::nn::Sequential mlp(int inputs, int hidden, int layers, int outputs) {
    torch::nn::Sequential net;
    int width = inputs;
    for (int k = 0; k < layers; ++k) {
        const bool last = k == layers - 1;
        net->push_back(torch::nn::Linear(width, last ? outputs : hidden));
        if (!last) net->push_back(torch::nn::ReLU());
        width = hidden;
    }
    return net;
}

std::vector<torch::nn::Linear> linears(torch::nn::Sequential& net) {
    std::vector<torch::nn::Linear> out;
    for (auto& m : net->children())
        if (auto l = std::dynamic_pointer_cast<torch::nn::LinearImpl>(m)) out.emplace_back(l);
    return out;
}

torch::Tensor runMlp(torch::nn::Sequential& net, const torch::Tensor& x, bool fused) {
    if (!fused) return net->forward(x);
    std::vector<torch::Tensor> weights, biases;
    for (auto& l : linears(net)) {
        weights.push_back(l->weight);
        biases.push_back(l->bias);
    }
    return fusedMlp(x, weights, biases);
}

Mlp exportMlp(torch::nn::Sequential& net) {
    Mlp m;
    for (auto& l : linears(net)) {
        DenseLayer d;
        d.inputs = int(l->weight.size(1));
        d.outputs = int(l->weight.size(0));
        auto w = l->weight.detach().contiguous();
        auto b = l->bias.detach().contiguous();
        d.weight.assign(w.data_ptr<float>(), w.data_ptr<float>() + w.numel());
        d.bias.assign(b.data_ptr<float>(), b.data_ptr<float>() + b.numel());
        m.layers.push_back(std::move(d));
    }
    return m;
}

void importMlp(torch::nn::Sequential& net, const Mlp& m, const char* what) {
    auto ls = linears(net);
    if (ls.size() != m.layers.size())
        throw std::runtime_error(fmt::format("{}: {} layers, the model has {}", what, m.layers.size(), ls.size()));
    torch::NoGradGuard guard;
    for (size_t k = 0; k < ls.size(); ++k) {
        const DenseLayer& d = m.layers[k];
        if (d.outputs != ls[k]->weight.size(0) || d.inputs != ls[k]->weight.size(1))
            throw std::runtime_error(fmt::format("{}: layer {} is {}x{}, the model's is {}x{}", what, k, d.outputs,
                                                 d.inputs, ls[k]->weight.size(0), ls[k]->weight.size(1)));
        ls[k]->weight.copy_(torch::from_blob(const_cast<float*>(d.weight.data()), {d.outputs, d.inputs}));
        ls[k]->bias.copy_(torch::from_blob(const_cast<float*>(d.bias.data()), {d.outputs}));
    }
}

// Multiplies the first layer's weights on the decoder's direction inputs (its first 2 per
// direction, NEUMIP.md §5) by `scale`: the trained network on s-scaled directions equals the
// exported one on plain directions.
void scaleDirectionColumns(Mlp& decoder, const DecoderLayout& layout, float scale) {
    if (scale == 1.0f || decoder.layers.empty()) return;
    DenseLayer& first = decoder.layers.front();
    const int directionInputs = layout.directionValues();
    for (int o = 0; o < first.outputs; ++o)
        for (int i = 0; i < directionInputs; ++i) first.weight[size_t(o) * first.inputs + i] *= scale;
}

Texture exportTexture(const torch::Tensor& t, int size) {
    Texture out;
    out.size = size;
    out.channels = int(t.size(1));
    auto c = t.detach().contiguous();
    out.texels.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    return out;
}

void importTexture(torch::Tensor& t, const Texture& in, const char* what) {
    if (int64_t(in.size) * in.size != t.size(0) || in.channels != t.size(1))
        throw std::runtime_error(fmt::format("{}: texture {}x{}x{} does not match the model", what, in.size, in.size,
                                             in.channels));
    torch::NoGradGuard guard;
    t.copy_(torch::from_blob(const_cast<float*>(in.texels.data()), {t.size(0), t.size(1)}));
}

// x, y of normalize(ωi + ωo) (model/guards.h's halfVector; ωi, ωo above the surface never cancel).
torch::Tensor halfVectorXy(const torch::Tensor& wi, const torch::Tensor& wo) {
    auto h = wi + wo;
    return (h / torch::clamp_min(h.norm(2, 1, true), 1e-8)).slice(1, 0, 2);
}

}  // namespace

torch::Tensor yuvExpShadow(const torch::Tensor& y, bool nonNegative) {
    static const torch::Tensor A = [] {
        auto a = torch::empty({3, 3});
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) a[r][c] = layout::kYuvToRgb[r][c];
        return a;
    }();
    auto logRgb = torch::matmul(y.slice(1, 0, 3), A.t());
    auto shadow = layout::kShadowFloor + torch::sigmoid(y.slice(1, 3, 6));
    auto rgb = (torch::exp(torch::clamp_max(logRgb, double(layout::kMaxLogRadiance))) - 1.0) * shadow;
    return nonNegative ? torch::relu(rgb) : rgb;
}

NeuMipModel::NeuMipModel(const ModelOptions& options, uint64_t seed, double initStddev) : options_(options) {
    torch::manual_seed(seed);
    const int R = options.resolution;
    for (int s = 0; s < options.levels; ++s) {
        const int n = R >> s;
        if (n < 1) throw std::runtime_error(fmt::format("{} levels do not fit a resolution of {}", options.levels, R));
        pyramid_.push_back(register_parameter(fmt::format("pyramid{}", s),
                                              torch::randn({int64_t(n) * n, options.channels}) * initStddev));
    }
    if (options.offset) {
        options_.offsetLevels = std::clamp(options.offsetLevels, 1, options.levels);
        offsetTexture_ = register_parameter("offset_texture", torch::zeros({int64_t(R) * R, options.offsetChannels}));
        offsetNetwork_ = register_module(
            "offset_network", mlp(options.offsetChannels + layout::kOffsetDirectionValues, options.offsetWidth(),
                                  options.offsetDepth(), layout::kOffsetOutputs));
    }
    decoder_ = register_module("decoder", mlp(options.decoderLayout.inputs(options.channels), options.hidden,
                                              options.layers, layout::headOutputs(Head::YuvExpShadow)));
}

std::vector<torch::Tensor> NeuMipModel::offsetLevels() {
    if (!storedOffsetLevels_.empty()) return storedOffsetLevels_;
    // A frozen T_off is not trained: its box-filtered levels are derived once, and again only
    // when the texture is written (a resume, an import: its version counter moves).
    if (frozen_ && !frozenOffsetLevels_.empty() && frozenOffsetVersion_ == offsetTexture_._version())
        return frozenOffsetLevels_;
    std::vector<torch::Tensor> out;
    const int R = options_.resolution;
    const int64_t c = options_.offsetChannels;
    auto t = frozen_ ? offsetTexture_ : periodicBlur(offsetTexture_, R, offsetBlurSigma);
    out.push_back(t);
    for (int s = 1; s < options_.offsetLevels; ++s) {
        const int n = R >> (s - 1);
        // [n*n, c] -> [1, c, n, n] -> 2x2 box -> back; rows stay v-up.
        auto img = out.back().view({1, n, n, c}).permute({0, 3, 1, 2});
        auto down = torch::avg_pool2d(img, 2);
        out.push_back(down.permute({0, 2, 3, 1}).reshape({int64_t(n / 2) * (n / 2), c}));
    }
    if (frozen_) {
        frozenOffsetLevels_ = out;
        frozenOffsetVersion_ = offsetTexture_._version();
    }
    return out;
}

std::vector<torch::Tensor> NeuMipModel::latentParameters() {
    std::vector<torch::Tensor> out = pyramid_;
    if (options_.offset) out.push_back(offsetTexture_);
    return out;
}

std::vector<torch::Tensor> NeuMipModel::networkParameters() {
    std::vector<torch::Tensor> out = decoder_->parameters();
    if (options_.offset)
        for (auto& p : offsetNetwork_->parameters()) out.push_back(p);
    return out;
}

void NeuMipModel::startFromFeatures(const std::vector<Texture>& chain, double scale, const std::string& what) {
    const int R = options_.resolution;
    if (chain.empty() || chain[0].size != R)
        throw std::runtime_error(fmt::format("{}: level 0 is {} texels wide, the model's resolution is {}", what,
                                             chain.empty() ? 0 : chain[0].size, R));
    if (int(chain.size()) < options_.levels)
        throw std::runtime_error(fmt::format("{}: {} MIP levels, the model has {}", what, chain.size(), options_.levels));
    const int C = chain[0].channels;
    for (size_t s = 0; s < chain.size(); ++s) {
        if (chain[s].size != (R >> s) || chain[s].channels != C)
            throw std::runtime_error(fmt::format("{}: MIP level {} is {}x{}x{}, expected {}x{}x{}", what, s, chain[s].size,
                                                 chain[s].size, chain[s].channels, R >> s, R >> s, C));
        for (float v : chain[s].texels)
            if (!std::isfinite(v)) throw std::runtime_error(fmt::format("{}: MIP level {} holds a non-finite value", what, s));
    }
    std::vector<double> mean(C, 0.0), deviation(C, 0.0);
    const size_t texels = size_t(R) * R;
    for (size_t t = 0; t < texels; ++t)
        for (int c = 0; c < C; ++c) mean[c] += chain[0].texels[t * C + c];
    for (int c = 0; c < C; ++c) mean[c] /= double(texels);
    for (size_t t = 0; t < texels; ++t)
        for (int c = 0; c < C; ++c) deviation[c] += std::pow(chain[0].texels[t * C + c] - mean[c], 2);
    for (int c = 0; c < C; ++c) deviation[c] = std::sqrt(deviation[c] / double(texels));

    torch::NoGradGuard guard;
    auto fill = [&](torch::Tensor& target, const Texture& level) {
        auto a = target.accessor<float, 2>();
        const int channels = std::min<int>(C, int(target.size(1)));
        for (int c = 0; c < channels; ++c) {
            if (deviation[c] < 0.01) continue;  // (nearly) constant: no information, keep the initialisation
            const double k = scale / deviation[c];
            for (int64_t t = 0; t < target.size(0); ++t) a[t][c] = float((level.texels[size_t(t) * C + c] - mean[c]) * k);
        }
    };
    for (int s = 0; s < options_.levels; ++s) fill(pyramid_[s], chain[s]);
    if (options_.offset) fill(offsetTexture_, chain[0]);
}

void NeuMipModel::freezeOffsetTexture() {
    if (!options_.offset || frozen_) return;
    {
        torch::NoGradGuard guard;
        offsetTexture_.copy_(periodicBlur(offsetTexture_, options_.resolution, offsetBlurSigma));
    }
    setOffsetFrozen(true);
}

std::vector<torch::Tensor> NeuMipModel::pyramidLevels(double blurSigma) {
    std::vector<torch::Tensor> levels = pyramid_;
    if (blurSigma > 0.0)
        for (int s = 0; s < options_.levels; ++s) {
            const double sigma = std::ldexp(blurSigma, -s);
            if (sigma >= 1.0 / 3.0) levels[s] = periodicBlur(pyramid_[s], options_.resolution >> s, sigma);
        }
    return levels;
}

void NeuMipModel::bakePyramidBlur(double sigma) {
    torch::NoGradGuard guard;
    const std::vector<torch::Tensor> blurred = pyramidLevels(sigma);
    for (int s = 0; s < options_.levels; ++s)
        if (!blurred[s].is_same(pyramid_[s])) pyramid_[s].copy_(blurred[s]);
    pyramidBlurSigma = 0.0;
}

void NeuMipModel::setOffsetFrozen(bool frozen) {
    frozen_ = frozen;
    frozenOffsetLevels_.clear();
    if (!options_.offset) return;
    offsetTexture_.set_requires_grad(!frozen);
    // Adam updates every tensor with a grad, even a zero one (momentum): drop it.
    if (frozen) offsetTexture_.mutable_grad() = torch::Tensor();
}

std::pair<torch::Tensor, torch::Tensor> NeuMipModel::marchOffset(const std::vector<torch::Tensor>& offsetTexture,
                                                                 const torch::Tensor& uv, const torch::Tensor& level,
                                                                 const torch::Tensor& woxy, const torch::Tensor& direction) {
    // model/offset.cpp: samples t_j = D j / N, the first j >= 1 with t_j >= s(u - t_j d), the
    // secant of t_{j-1}, t_j. The search runs without gradients on the samples 1..N-1 (j = N ends
    // the march anyway, since s < D); only the bracketing pair is evaluated again with them (the hit
    // depends on the two surface depths).
    const int n = options_.marchSamples;
    const double maxDepth = options_.marchDepth;
    const double stepDepth = maxDepth / n;
    const int64_t batch = uv.size(0);
    auto surfaceAt = [&](const torch::Tensor& u, const torch::Tensor& lookupLevel, const torch::Tensor& wo) {
        auto raw = runMlp(offsetNetwork_, torch::cat({trilinearLookup(offsetTexture, u, lookupLevel), wo}, 1), options_.fusedMlp);
        return maxDepth * torch::sigmoid(raw);
    };
    torch::Tensor hitIndex = torch::full({batch}, n, torch::kLong);  // [B]: j of each query
    if (n > 1) {
        torch::NoGradGuard guard;
        const int searched = n - 1;
        auto depths = torch::arange(1, n, torch::kFloat) * stepDepth;  // t_1 .. t_{N-1}
        auto rays = depths.repeat_interleave(batch).unsqueeze(1);      // sample j's block of B rows
        auto u = (uv.repeat({searched, 1}) - rays * direction.repeat({searched, 1})).contiguous();
        auto s = surfaceAt(u, level.repeat({searched}).contiguous(), woxy.repeat({searched, 1})).view({searched, batch});
        // Row N - 1 stands for j = N, which ends the march where no earlier sample does.
        auto below = torch::cat({depths.unsqueeze(1) >= s, torch::ones({1, batch}, torch::kBool)});
        hitIndex = below.to(torch::kInt).argmax(0) + 1;  // the first true
    }
    auto previousRay = ((hitIndex - 1).to(torch::kFloat) * stepDepth).unsqueeze(1);
    auto ray = previousRay + stepDepth;
    auto previousSurface = surfaceAt((uv - previousRay * direction).contiguous(), level, woxy);
    auto surface = surfaceAt((uv - ray * direction).contiguous(), level, woxy);
    // Both are >= 0 in exact arithmetic; the batched search may round a hair the other way.
    auto above = torch::clamp_min(previousSurface - previousRay, 0.0);
    auto beneath = torch::clamp_min(ray - surface, 0.0);
    auto hit = previousRay + stepDepth * above / torch::clamp_min(above + beneath, 1e-12);
    return {(uv - hit * direction).contiguous(), -hit};
}

torch::Tensor NeuMipModel::forward(const QueryBatch& q, bool nonNegative) {
    torch::Tensor uv = q.uv;
    torch::Tensor depth;  // the last step's r, which the light read follows
    auto woxy = q.wo.slice(1, 0, 2);
    if (options_.offset) {
        auto offLevel = torch::clamp_max(q.level, float(options_.offsetLevels - 1)).contiguous();
        auto cosine = torch::clamp_min(q.wo.slice(1, 2, 3), options_.minCos);
        const std::vector<torch::Tensor> offsetTexture = offsetLevels();
        if (options_.marchSamples > 0)
            std::tie(uv, depth) = marchOffset(offsetTexture, q.uv, offLevel, woxy, woxy / cosine);
        else
            for (int step = 0; step < options_.offsetSteps; ++step) {
                auto tOff = trilinearLookup(offsetTexture, uv, offLevel);
                depth = runMlp(offsetNetwork_, torch::cat({tOff, woxy}, 1), options_.fusedMlp);
                uv = (q.uv + depth * woxy / cosine).contiguous();
            }
    }
    const std::vector<torch::Tensor> levels = pyramidLevels(pyramidBlurSigma);
    auto v = trilinearLookup(levels, uv, q.level);
    std::vector<torch::Tensor> inputs;
    for (DirectionInput d : options_.decoderLayout.directions) {
        if (d == DirectionInput::Wi) inputs.push_back(q.wi.slice(1, 0, 2));
        if (d == DirectionInput::Wo) inputs.push_back(woxy);
        if (d == DirectionInput::Half) inputs.push_back(halfVectorXy(q.wi, q.wo));
    }
    if (options_.directionScale != 1.0)
        for (auto& input : inputs) input = input * options_.directionScale;
    inputs.push_back(v);
    if (const auto& light = options_.decoderLayout.lightRead) {
        // model/light_read.h: u_L = u' - s r ωi.xy / max(ωi.z, c) per scale s; r = 0 without the offset.
        torch::Tensor shadowRay;  // r ωi.xy / max(ωi.z, c)
        if (depth.defined())
            shadowRay = depth * q.wi.slice(1, 0, 2) / torch::clamp_min(q.wi.slice(1, 2, 3), light->minCos);
        for (float scale : light->scales) {
            const torch::Tensor uvLight = shadowRay.defined() ? (uv - double(scale) * shadowRay).contiguous() : uv;
            inputs.push_back(trilinearLookup(levels, uvLight, q.level));
        }
    }
    auto rgb = yuvExpShadow(runMlp(decoder_, torch::cat(inputs, 1), options_.fusedMlp), nonNegative);
    return options_.decoderLayout.cosineFactored ? rgb * q.wi.slice(1, 2, 3) : rgb;
}

Material NeuMipModel::toMaterial(const std::string& name, float baseRadius) {
    Material m;
    m.name = name;
    m.baseRadius = baseRadius;
    m.pyramid.resolution = options_.resolution;
    m.pyramid.channels = options_.channels;
    for (size_t s = 0; s < pyramid_.size(); ++s)
        m.pyramid.levels.push_back(exportTexture(pyramid_[s], options_.resolution >> s));
    if (options_.offset) {
        OffsetModule off;
        torch::NoGradGuard guard;
        off.texture = buildMipChain(exportTexture(offsetLevels()[0], options_.resolution), options_.offsetLevels);
        off.minCos = options_.minCos;
        off.steps = options_.offsetSteps;
        if (options_.marchSamples > 0)
            off.march = OffsetModule::March{options_.marchSamples, float(options_.marchDepth)};
        off.network = exportMlp(offsetNetwork_);
        m.offset = std::move(off);
    }
    m.decoder = exportMlp(decoder_);
    scaleDirectionColumns(m.decoder, options_.decoderLayout, float(options_.directionScale));
    m.decoderLayout = options_.decoderLayout;
    m.head = Head::YuvExpShadow;
    return m;
}

void NeuMipModel::loadFrom(const Material& material) {
    if (material.pyramid.levelCount() != options_.levels || material.pyramid.resolution != options_.resolution)
        throw std::runtime_error("material pyramid does not match the model's levels or resolution");
    for (int s = 0; s < options_.levels; ++s) importTexture(pyramid_[s], material.pyramid.levels[s], "pyramid");
    if (material.offset.has_value() != options_.offset)
        throw std::runtime_error("material and model disagree on the offset module");
    if (options_.offset) {
        if (material.offset->texture.levelCount() != options_.offsetLevels)
            throw std::runtime_error("material offset texture has a different level count");
        importTexture(offsetTexture_, material.offset->texture.levels[0], "offset");
        storedOffsetLevels_.clear();
        for (int s = 0; s < options_.offsetLevels; ++s) {
            const int n = options_.resolution >> s;
            auto t = torch::empty({int64_t(n) * n, options_.offsetChannels});
            importTexture(t, material.offset->texture.levels[s], "offset");
            storedOffsetLevels_.push_back(t);
        }
        importMlp(offsetNetwork_, material.offset->network, "offset network");
        options_.minCos = material.offset->minCos;
        options_.offsetSteps = material.offset->steps;
        options_.marchSamples = material.offset->march ? material.offset->march->samples : 0;
        if (material.offset->march) options_.marchDepth = material.offset->march->depth;
        setOffsetFrozen(true);  // the material's texture is final: no curriculum blur
    }
    if (material.decoderLayout != options_.decoderLayout)
        throw std::runtime_error("material and model disagree on the decoder's inputs or cosine factor");
    Mlp decoder = material.decoder;
    scaleDirectionColumns(decoder, options_.decoderLayout, float(1.0 / options_.directionScale));
    importMlp(decoder_, decoder, "decoder");
    if (material.head != Head::YuvExpShadow) throw std::runtime_error("only the yuv_exp_shadow head is trained");
}

}  // namespace neumip::train
