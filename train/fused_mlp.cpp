#include "train/fused_mlp.h"
#include "train/vec.h"

#include <algorithm>

namespace neumip::train {
namespace {

using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

// Every width is padded to whole vectors of kLanes floats with zero weights, so the padding
// adds nothing to a product and its activations stay 0.
using namespace vec;
// Samples per block: 8 rows x 2 vectors of accumulators fill 16 of AVX-512's 32 registers.
constexpr int kRows = 8;
constexpr int kColumnsPerBlock = 2 * kLanes;

int padded(int64_t n) { return int((n + kLanes - 1) / kLanes * kLanes); }

enum class Epilogue { None, Relu, MaskedByPositive };

// y[r][c0 + ·] for R rows and V vectors of columns: bias + Σ_k a[r][k] b[k][c0 + ·], then the
// epilogue (ReLU, or zero where mask[r][c0 + ·] <= 0: ReLU's backward through its output).
// The loops over r and v are unrolled completely so that acc lives in registers.
template <int R, int V>
NEUMIP_INLINE void productBlock(const float* a, int K, const float* b, int n, int c0, const float* bias, float* y,
                                const float* mask, Epilogue epilogue) {
    Vec acc[R][V];
    #pragma GCC unroll 16
    for (int v = 0; v < V; ++v) {
        const Vec init = bias ? load(bias + c0 + v * kLanes) : Vec{};
        #pragma GCC unroll 16
        for (int r = 0; r < R; ++r) acc[r][v] = init;
    }
    for (int k = 0; k < K; ++k) {
        Vec w[V];
        #pragma GCC unroll 16
        for (int v = 0; v < V; ++v) w[v] = load(b + size_t(k) * n + c0 + v * kLanes);
        #pragma GCC unroll 16
        for (int r = 0; r < R; ++r) {
            const float s = a[size_t(r) * K + k];
            #pragma GCC unroll 16
            for (int v = 0; v < V; ++v) acc[r][v] += s * w[v];
        }
    }
    const Vec zero{};
    #pragma GCC unroll 16
    for (int r = 0; r < R; ++r)
        #pragma GCC unroll 16
        for (int v = 0; v < V; ++v) {
            Vec out = acc[r][v];
            if (epilogue == Epilogue::Relu) out = out > zero ? out : zero;
            if (epilogue == Epilogue::MaskedByPositive) out = load(mask + size_t(r) * n + c0 + v * kLanes) > zero ? out : zero;
            store(y + size_t(r) * n + c0 + v * kLanes, out);
        }
}

// y [rows, n] = epilogue(a [rows, K] b [K, n] + bias [n]); n a multiple of kLanes, bias and
// mask optional (mask [rows, n]).
__attribute__((target_clones("avx512f", "avx2", "default")))
void product(const float* a, int64_t rows, int K, const float* b, int n, const float* bias, float* y,
             const float* mask, Epilogue epilogue) {
    for (int c0 = 0; c0 < n; c0 += kColumnsPerBlock) {
        const bool two = c0 + kColumnsPerBlock <= n;
        int64_t i = 0;
        for (; i + kRows <= rows; i += kRows) {
            const float* m = mask ? mask + i * n : nullptr;
            if (two) productBlock<kRows, 2>(a + i * K, K, b, n, c0, bias, y + i * n, m, epilogue);
            else productBlock<kRows, 1>(a + i * K, K, b, n, c0, bias, y + i * n, m, epilogue);
        }
        for (; i < rows; ++i) {
            const float* m = mask ? mask + i * n : nullptr;
            if (two) productBlock<1, 2>(a + i * K, K, b, n, c0, bias, y + i * n, m, epilogue);
            else productBlock<1, 1>(a + i * K, K, b, n, c0, bias, y + i * n, m, epilogue);
        }
    }
}

// dw[j0 + r][k0 + ·] += Σ_i g[i][j0 + r] x[i][k0 + ·] over `count` rows, for 8 r and V vectors.
template <int V>
NEUMIP_INLINE void outerProductBlock(const float* g, int ng, const float* x, int nx, int64_t count, float* dw) {
    Vec acc[kRows][V];
    #pragma GCC unroll 16
    for (int r = 0; r < kRows; ++r)
        #pragma GCC unroll 16
        for (int v = 0; v < V; ++v) acc[r][v] = load(dw + size_t(r) * nx + v * kLanes);
    for (int64_t i = 0; i < count; ++i) {
        Vec xv[V];
        #pragma GCC unroll 16
        for (int v = 0; v < V; ++v) xv[v] = load(x + size_t(i) * nx + v * kLanes);
        #pragma GCC unroll 16
        for (int r = 0; r < kRows; ++r) {
            const float s = g[size_t(i) * ng + r];
            #pragma GCC unroll 16
            for (int v = 0; v < V; ++v) acc[r][v] += s * xv[v];
        }
    }
    #pragma GCC unroll 16
    for (int r = 0; r < kRows; ++r)
        #pragma GCC unroll 16
        for (int v = 0; v < V; ++v) store(dw + size_t(r) * nx + v * kLanes, acc[r][v]);
}

// dw [ng, nx] = g^T x and db [ng] = Σ_i g[i] for g [rows, ng], x [rows, nx] (multiples of kLanes).
// Rows go in chunks that stay in cache while every block of dw passes over them.
__attribute__((target_clones("avx512f", "avx2", "default")))
void weightGradient(const float* g, const float* x, int64_t rows, int ng, int nx, float* dw, float* db) {
    std::fill(dw, dw + size_t(ng) * nx, 0.0f);
    std::fill(db, db + ng, 0.0f);
    constexpr int64_t kChunk = 256;
    for (int64_t i0 = 0; i0 < rows; i0 += kChunk) {
        const int64_t count = std::min(kChunk, rows - i0);
        const float* gc = g + i0 * ng;
        const float* xc = x + i0 * nx;
        for (int j0 = 0; j0 < ng; j0 += kRows)
            for (int k0 = 0; k0 < nx; k0 += kColumnsPerBlock) {
                float* block = dw + size_t(j0) * nx + k0;
                if (k0 + kColumnsPerBlock <= nx) outerProductBlock<2>(gc + j0, ng, xc + k0, nx, count, block);
                else outerProductBlock<1>(gc + j0, ng, xc + k0, nx, count, block);
            }
        for (int j0 = 0; j0 < ng; j0 += kLanes) {
            Vec s = load(db + j0);
            for (int64_t i = 0; i < count; ++i) s += load(gc + size_t(i) * ng + j0);
            store(db + j0, s);
        }
    }
}

// The weight [out, in] zero-padded to [rows, columns], transposed or not.
torch::Tensor paddedWeight(const torch::Tensor& weight, int rows, int columns, bool transposed) {
    auto out = torch::zeros({rows, columns}, weight.options().requires_grad(false));
    auto w = weight.detach();
    (transposed ? out.slice(0, 0, w.size(1)).slice(1, 0, w.size(0)) : out.slice(0, 0, w.size(0)).slice(1, 0, w.size(1)))
        .copy_(transposed ? w.t() : w);
    return out;
}

torch::Tensor paddedColumns(const torch::Tensor& t, int columns) {
    if (t.size(1) == columns && t.is_contiguous()) return t;
    auto out = torch::zeros({t.size(0), columns}, t.options().requires_grad(false));
    out.slice(1, 0, t.size(1)).copy_(t);
    return out;
}

class FusedMlp : public torch::autograd::Function<FusedMlp> {
public:
    // parameters: weight 0, bias 0, weight 1, bias 1, ...
    static variable_list forward(AutogradContext* ctx, const torch::Tensor& x, at::TensorList parameters) {
        const size_t layers = parameters.size() / 2;
        const int64_t B = x.size(0);
        // activations[k]: layer k's input, padded; activations[0] is x, copied also where it needs no
        // padding, so that a later write to x cannot change the backward pass.
        torch::Tensor input = paddedColumns(x.detach(), padded(x.size(1)));
        if (input.data_ptr() == x.data_ptr()) input = input.clone();
        std::vector<torch::Tensor> activations{input};
        for (size_t k = 0; k < layers; ++k) {
            const torch::Tensor& a = activations.back();
            const int K = int(a.size(1)), n = padded(parameters[2 * k].size(0));
            const auto wt = paddedWeight(parameters[2 * k], K, n, true);
            auto bias = torch::zeros({n}, wt.options());
            bias.slice(0, 0, parameters[2 * k + 1].size(0)).copy_(parameters[2 * k + 1].detach());
            auto y = torch::empty({B, n}, wt.options());
            product(a.data_ptr<float>(), B, K, wt.data_ptr<float>(), n, bias.data_ptr<float>(), y.data_ptr<float>(),
                    nullptr, k + 1 < layers ? Epilogue::Relu : Epilogue::None);
            activations.push_back(y);
        }
        const int64_t outputs = parameters[2 * (layers - 1)].size(0);
        torch::Tensor out = activations.back().slice(1, 0, outputs).contiguous();
        activations.pop_back();  // the output is not needed by the backward pass
        ctx->save_for_backward(variable_list(parameters.begin(), parameters.end()));
        ctx->saved_data["activations"] = activations;
        ctx->saved_data["inputs"] = x.size(1);
        ctx->saved_data["input_grad"] = x.requires_grad();
        return {out};
    }

    static variable_list backward(AutogradContext* ctx, variable_list gradOutputs) {
        const variable_list parameters = ctx->get_saved_variables();
        const std::vector<torch::Tensor> activations = ctx->saved_data["activations"].toTensorVector();
        const size_t layers = parameters.size() / 2;
        const int64_t B = activations[0].size(0);
        variable_list grads(1 + parameters.size());
        // dz: the gradient with respect to layer k's output before its ReLU, padded.
        torch::Tensor dz = paddedColumns(gradOutputs[0].contiguous(), padded(parameters[2 * (layers - 1)].size(0)));
        for (size_t k = layers; k-- > 0;) {
            const torch::Tensor& a = activations[k];
            const torch::Tensor& weight = parameters[2 * k];
            const int K = int(a.size(1)), n = int(dz.size(1));
            auto dw = torch::empty({n, K}, a.options());
            auto db = torch::empty({n}, a.options());
            weightGradient(dz.data_ptr<float>(), a.data_ptr<float>(), B, n, K, dw.data_ptr<float>(), db.data_ptr<float>());
            grads[1 + 2 * k] = dw.slice(0, 0, weight.size(0)).slice(1, 0, weight.size(1)).contiguous();
            grads[2 + 2 * k] = db.slice(0, 0, weight.size(0)).contiguous();
            if (k == 0 && !ctx->saved_data["input_grad"].toBool()) break;
            const auto w = paddedWeight(weight, n, K, false);
            auto dx = torch::empty({B, K}, a.options());
            // Layer k's input is layer k-1's ReLU output: its backward keeps dx where that is > 0.
            product(dz.data_ptr<float>(), B, n, w.data_ptr<float>(), K, nullptr, dx.data_ptr<float>(),
                    k > 0 ? a.data_ptr<float>() : nullptr, k > 0 ? Epilogue::MaskedByPositive : Epilogue::None);
            dz = dx;
        }
        if (ctx->saved_data["input_grad"].toBool()) grads[0] = dz.slice(1, 0, ctx->saved_data["inputs"].toInt()).contiguous();
        return grads;
    }
};

}  // namespace

torch::Tensor fusedMlp(const torch::Tensor& x, const std::vector<torch::Tensor>& weights,
                       const std::vector<torch::Tensor>& biases) {
    TORCH_CHECK(!weights.empty() && weights.size() == biases.size(), "fusedMlp: one bias per weight, at least one layer");
    TORCH_CHECK(x.dim() == 2 && x.scalar_type() == torch::kFloat && x.device().is_cpu(),
                "fusedMlp: x must be a float CPU tensor [B, in]");
    std::vector<torch::Tensor> parameters;
    int64_t inputs = x.size(1);
    for (size_t k = 0; k < weights.size(); ++k) {
        TORCH_CHECK(weights[k].dim() == 2 && weights[k].size(1) == inputs && weights[k].scalar_type() == torch::kFloat,
                    "fusedMlp: layer ", k, "'s weight must be float [out, ", inputs, "]");
        TORCH_CHECK(biases[k].dim() == 1 && biases[k].size(0) == weights[k].size(0), "fusedMlp: layer ", k,
                    "'s bias must be [", weights[k].size(0), "]");
        parameters.push_back(weights[k]);
        parameters.push_back(biases[k]);
        inputs = weights[k].size(0);
    }
    return FusedMlp::apply(x, at::TensorList(parameters))[0];
}

}  // namespace neumip::train
