#include "train/latent_blur.h"
#include "train/vec.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <torch/fft.h>

#include "imaging/periodic_blur.h"

namespace neumip::train {
namespace {

using namespace vec;

// i modulo n in 0 .. n - 1, for negative i too: the texel a periodic offset lands on.
int wrap(int i, int n) { return (i % n + n) % n; }

// The kernel as taps: offsets d (ascending) and weights w_d, out[i] = Σ_d w_d in[(i + d) mod n].
// Offsets -h .. h, or 0 .. n - 1 with the folded weights where the kernel covers the period.
struct Taps {
    std::vector<int> offset;
    std::vector<float> weight;
    Taps(int n, double sigma) {
        const std::vector<double> w = periodicGaussianKernel(sigma, n);
        const int h = int(std::ceil(4.0 * sigma));
        const int first = 2 * h + 1 >= n ? 0 : -h, last = 2 * h + 1 >= n ? n - 1 : h;
        for (int d = first; d <= last; ++d) {
            offset.push_back(d);
            weight.push_back(float(w[size_t(wrap(d, n))]));
        }
    }
};

// out[k] = Σ_t weight[t] source[t][k] for k < length: 4 vectors of accumulators per pass over the
// taps, so each output is stored once and the sources are streamed.
__attribute__((target_clones("avx512f", "avx2", "default")))
void weightedSum(const float* const* source, const float* weight, int taps, int length, float* out) {
    int k = 0;
    for (; k + 4 * kLanes <= length; k += 4 * kLanes) {
        Vec acc[4] = {};
        for (int t = 0; t < taps; ++t) {
            const float* s = source[t] + k;
            #pragma GCC unroll 4
            for (int v = 0; v < 4; ++v) acc[v] += weight[t] * load(s + v * kLanes);
        }
        #pragma GCC unroll 4
        for (int v = 0; v < 4; ++v) store(out + k + v * kLanes, acc[v]);
    }
    for (; k < length; ++k) {
        float acc = 0.0f;
        for (int t = 0; t < taps; ++t) acc += weight[t] * source[t][k];
        out[k] = acc;
    }
}

// The separable blur of x [n, n * c] (rows j, then texels i and channels): first along j, row j
// of the result the weighted sum of rows j + d; then along i, within each row, as the same sum
// over copies of the row shifted by d texels (d * c floats), read from one periodically padded row.
torch::Tensor directBlur(const torch::Tensor& texture, int n, double sigma) {
    const torch::Tensor x = texture.contiguous();
    const int64_t c = x.size(1), rowLength = n * c;
    const Taps taps(n, sigma);
    const int count = int(taps.offset.size()), first = taps.offset.front(), last = taps.offset.back();
    auto mid = torch::empty({int64_t(n), rowLength});
    auto out = torch::empty_like(x, torch::MemoryFormat::Contiguous);
    const float* in = x.data_ptr<float>();
    float* m = mid.data_ptr<float>();
    float* o = out.data_ptr<float>();
    std::vector<const float*> sources(static_cast<size_t>(count));
    for (int j = 0; j < n; ++j) {
        for (int t = 0; t < count; ++t) sources[size_t(t)] = in + wrap(j + taps.offset[size_t(t)], n) * rowLength;
        weightedSum(sources.data(), taps.weight.data(), count, int(rowLength), m + j * rowLength);
    }
    // Padded row: texels first .. n - 1 + last, so that texel i + d sits at (i + d - first) * c.
    std::vector<float> padded(size_t((n + last - first) * c));
    for (int t = 0; t < count; ++t) sources[size_t(t)] = padded.data() + (taps.offset[size_t(t)] - first) * c;
    for (int j = 0; j < n; ++j) {
        const float* row = m + j * rowLength;
        for (int i = first; i < n + last; ++i)
            std::memcpy(padded.data() + (i - first) * c, row + wrap(i, n) * c, size_t(c) * sizeof(float));
        weightedSum(sources.data(), taps.weight.data(), count, int(rowLength), o + j * rowLength);
    }
    return out;
}

// The kernel is symmetric, so the blur is its own adjoint: its backward is the blur of the
// incoming gradient.
struct DirectBlurFunction : torch::autograd::Function<DirectBlurFunction> {
    static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x, int64_t n, double sigma) {
        if (x.dim() != 2 || x.size(0) != n * n || x.scalar_type() != torch::kFloat)
            throw std::invalid_argument("periodicBlur: the texture is not a float [N * N, c] tensor");
        ctx->saved_data["n"] = n;
        ctx->saved_data["sigma"] = sigma;
        return directBlur(x, int(n), sigma);
    }
    static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                   torch::autograd::variable_list grad) {
        return {directBlur(grad[0], int(ctx->saved_data["n"].toInt()), ctx->saved_data["sigma"].toDouble()),
                torch::Tensor(), torch::Tensor()};
    }
};

// Circulant matrix of the periodic Gaussian on n texels (imaging/periodic_blur.h's kernel).
torch::Tensor circulantGaussian(int n, double sigma) {
    const std::vector<double> w = periodicGaussianKernel(sigma, n);
    auto k = torch::empty({n, n});
    auto a = k.accessor<float, 2>();
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) a[i][j] = float(w[size_t(wrap(j - i, n))]);
    return k;
}

// K x for the circulant Gaussian K on n rows of x [n, m]. The kernel is truncated at 4σ, so K has
// only 2h + 1 non-zero diagonals (h = ceil(4σ)): each block of B output rows reads B + 2h rows of
// x padded periodically by h, and every block multiplies the same B x (B + 2h) band. The same
// taps as the dense product, a fraction (B + 2h) / n of its multiply-adds (the curriculum blurs
// the 256² textures with σ from 8 down to 1 texels: 0.38 to 0.16).
struct BandedBlur {
    static constexpr int B = 32;
    int n, h;
    torch::Tensor band;  // [B, B + 2h]

    static bool applies(int n, double sigma) { return n % B == 0 && B + 2 * int(std::ceil(4.0 * sigma)) < n; }
    BandedBlur(int n, double sigma) : n(n), h(int(std::ceil(4.0 * sigma))), band(torch::zeros({B, B + 2 * h})) {
        const std::vector<double> w = periodicGaussianKernel(sigma, n);
        auto a = band.accessor<float, 2>();
        // Output row i of a block reads padded rows i .. i + 2h, i.e. offsets -h .. h.
        for (int i = 0; i < B; ++i)
            for (int d = -h; d <= h; ++d) a[i][i + h + d] = float(w[(d + n) % n]);
    }
    torch::Tensor operator()(const torch::Tensor& x) const {
        torch::NoGradGuard guard;
        const auto padded = torch::cat({x.slice(0, n - h, n), x, x.slice(0, 0, h)});
        auto out = torch::empty_like(x, torch::MemoryFormat::Contiguous);
        for (int r = 0; r < n; r += B) {
            auto rows = out.slice(0, r, r + B);  // contiguous: whole rows of a row-major tensor
            torch::mm_out(rows, band, padded.slice(0, r, r + B + 2 * h));
        }
        return out;
    }
};

// The Gaussian is symmetric, so K is: the gradient of K x is K times the incoming gradient.
// One hand-written backward instead of autograd's through every block's slice.
struct BandedBlurFunction : torch::autograd::Function<BandedBlurFunction> {
    static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x, int64_t n, double sigma) {
        ctx->saved_data["n"] = n;
        ctx->saved_data["sigma"] = sigma;
        return BandedBlur(int(n), sigma)(x.contiguous());
    }
    static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                   torch::autograd::variable_list grad) {
        const BandedBlur blur(int(ctx->saved_data["n"].toInt()), ctx->saved_data["sigma"].toDouble());
        return {blur(grad[0].contiguous()), torch::Tensor(), torch::Tensor()};
    }
};

torch::Tensor blurRows(const torch::Tensor& x, int n, double sigma, bool banded) {
    if (!banded || !BandedBlur::applies(n, sigma)) return torch::matmul(circulantGaussian(n, sigma), x);
    return BandedBlurFunction::apply(x, int64_t(n), sigma);
}

// The circulant K is diagonal in the Fourier basis: its eigenvalues are the DFT of its kernel,
// real because the kernel is symmetric, and the 2-D blur K ⊗ K has their outer product. So the
// blur is rfft2, a product by that real spectrum, irfft2: the same operator as the products
// above at O(n² log n) whatever σ, differentiated by autograd through the two transforms.
torch::Tensor fftBlur(const torch::Tensor& texture, int n, double sigma) {
    const int64_t c = texture.size(1);
    const std::vector<double> w = periodicGaussianKernel(sigma, n);
    auto kernel = torch::empty({n}, torch::kDouble);
    std::copy(w.begin(), w.end(), kernel.data_ptr<double>());
    const auto columns = torch::real(torch::fft::rfft(kernel)).to(torch::kFloat);  // [n / 2 + 1]
    const auto rows = torch::real(torch::fft::fft(kernel)).to(torch::kFloat);      // [n]
    const auto spectrum = rows.unsqueeze(1) * columns.unsqueeze(0);           // [n, n / 2 + 1]
    auto planes = texture.view({n, n, c}).permute({2, 0, 1});                // [c, rows, columns]
    auto blurred = torch::fft::irfft2(torch::fft::rfft2(planes) * spectrum, std::vector<int64_t>{n, n});
    return blurred.permute({1, 2, 0}).reshape({int64_t(n) * n, c}).contiguous();  // the lookups read it by pointer
}

}  // namespace

torch::Tensor periodicBlur(const torch::Tensor& texture, int size, double sigma, BlurMethod method) {
    if (sigma <= 0.0) return texture;
    if (method == BlurMethod::Direct) return DirectBlurFunction::apply(texture, int64_t(size), sigma);
    if (method == BlurMethod::Fft) return fftBlur(texture, size, sigma);
    const bool banded = method == BlurMethod::Banded;
    const int64_t c = texture.size(1);
    // Rows (v) first: [N_j, N_i * c]; then columns (u) with the axes swapped.
    auto t = blurRows(texture.view({size, size * c}), size, sigma, banded);
    t = t.view({size, size, c}).transpose(0, 1).reshape({size, size * c});
    t = blurRows(t, size, sigma, banded);
    return t.view({size, size, c}).transpose(0, 1).reshape({size * size, c});
}

}  // namespace neumip::train
