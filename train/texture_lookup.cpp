#include "train/texture_lookup.h"

#include <cmath>

namespace neumip::train {
namespace {

using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

// One bilinear tap set of one sample on one level: four texel indices and the fractions.
struct Bilinear {
    int64_t t00, t10, t01, t11;  // (i, j), (i+1, j), (i, j+1), (i+1, j+1), wrapped
    float fx, fy;
};

inline Bilinear bilinear(float u, float v, int n) {
    const float x = u * float(n) - 0.5f, y = v * float(n) - 0.5f;
    const float x0 = std::floor(x), y0 = std::floor(y);
    int i0 = int(x0) % n, j0 = int(y0) % n;
    if (i0 < 0) i0 += n;
    if (j0 < 0) j0 += n;
    const int i1 = i0 + 1 == n ? 0 : i0 + 1, j1 = j0 + 1 == n ? 0 : j0 + 1;
    return {int64_t(j0) * n + i0, int64_t(j0) * n + i1, int64_t(j1) * n + i0, int64_t(j1) * n + i1, x - x0, y - y0};
}

// The two levels of a sample and their weights; the second weight is 0 at integer levels.
struct LevelBlend {
    int l0, l1;
    float w0, w1;
};

inline LevelBlend blend(float level, int levelCount) {
    const float lf = std::floor(level);
    const int l0 = std::clamp(int(lf), 0, levelCount - 1);
    const int l1 = std::min(l0 + 1, levelCount - 1);
    const float t = std::clamp(level - lf, 0.0f, 1.0f);
    return {l0, l1, 1.0f - t, t};
}

class TrilinearLookup : public torch::autograd::Function<TrilinearLookup> {
public:
    static variable_list forward(AutogradContext* ctx, at::TensorList levels, const torch::Tensor& uv,
                                 const torch::Tensor& level) {
        const int L = int(levels.size());
        const int64_t B = uv.size(0), c = levels[0].size(1);
        std::vector<const float*> tex(L);
        std::vector<int> size(L);
        for (int s = 0; s < L; ++s) {
            tex[s] = levels[s].data_ptr<float>();
            size[s] = int(std::lround(std::sqrt(double(levels[s].size(0)))));
        }
        auto out = torch::zeros({B, c}, uv.options());
        const float* puv = uv.data_ptr<float>();
        const float* pl = level.data_ptr<float>();
        float* po = out.data_ptr<float>();
        for (int64_t b = 0; b < B; ++b) {
            const LevelBlend lb = blend(pl[b], L);
            float* o = po + b * c;
            for (int k = 0; k < 2; ++k) {
                const int s = k == 0 ? lb.l0 : lb.l1;
                const float w = k == 0 ? lb.w0 : lb.w1;
                if (w == 0.0f) continue;
                const Bilinear q = bilinear(puv[2 * b], puv[2 * b + 1], size[s]);
                const float w00 = w * (1 - q.fx) * (1 - q.fy), w10 = w * q.fx * (1 - q.fy);
                const float w01 = w * (1 - q.fx) * q.fy, w11 = w * q.fx * q.fy;
                const float *a = tex[s] + q.t00 * c, *bb = tex[s] + q.t10 * c;
                const float *d = tex[s] + q.t01 * c, *e = tex[s] + q.t11 * c;
                for (int64_t ch = 0; ch < c; ++ch) o[ch] += w00 * a[ch] + w10 * bb[ch] + w01 * d[ch] + w11 * e[ch];
            }
        }
        variable_list saved(levels.begin(), levels.end());
        saved.push_back(uv);
        saved.push_back(level);
        ctx->save_for_backward(saved);
        ctx->saved_data["uv_grad"] = uv.requires_grad();
        return {out};
    }

    static variable_list backward(AutogradContext* ctx, variable_list gradOutputs) {
        const variable_list saved = ctx->get_saved_variables();
        const int L = int(saved.size()) - 2;
        const torch::Tensor& uv = saved[L];
        const torch::Tensor& level = saved[L + 1];
        const bool uvGrad = ctx->saved_data["uv_grad"].toBool();
        const torch::Tensor g = gradOutputs[0].contiguous();
        const int64_t B = uv.size(0), c = saved[0].size(1);
        variable_list grads(L + 2);
        std::vector<float*> gtex(L);
        std::vector<const float*> tex(L);
        std::vector<int> size(L);
        for (int s = 0; s < L; ++s) {
            grads[s] = torch::zeros_like(saved[s]);
            gtex[s] = grads[s].data_ptr<float>();
            tex[s] = saved[s].data_ptr<float>();
            size[s] = int(std::lround(std::sqrt(double(saved[s].size(0)))));
        }
        torch::Tensor guv;
        float* pguv = nullptr;
        if (uvGrad) {
            guv = torch::zeros_like(uv);
            pguv = guv.data_ptr<float>();
        }
        const float* puv = uv.data_ptr<float>();
        const float* pl = level.data_ptr<float>();
        const float* pg = g.data_ptr<float>();
        for (int64_t b = 0; b < B; ++b) {
            const LevelBlend lb = blend(pl[b], L);
            const float* gb = pg + b * c;
            for (int k = 0; k < 2; ++k) {
                const int s = k == 0 ? lb.l0 : lb.l1;
                const float w = k == 0 ? lb.w0 : lb.w1;
                if (w == 0.0f) continue;
                const Bilinear q = bilinear(puv[2 * b], puv[2 * b + 1], size[s]);
                const float w00 = w * (1 - q.fx) * (1 - q.fy), w10 = w * q.fx * (1 - q.fy);
                const float w01 = w * (1 - q.fx) * q.fy, w11 = w * q.fx * q.fy;
                float *a = gtex[s] + q.t00 * c, *bb = gtex[s] + q.t10 * c;
                float *d = gtex[s] + q.t01 * c, *e = gtex[s] + q.t11 * c;
                for (int64_t ch = 0; ch < c; ++ch) {
                    a[ch] += w00 * gb[ch];
                    bb[ch] += w10 * gb[ch];
                    d[ch] += w01 * gb[ch];
                    e[ch] += w11 * gb[ch];
                }
                if (pguv) {
                    // d/dfx and d/dfy of the bilinear blend, times dfx/du = dfy/dv = N.
                    const float *ta = tex[s] + q.t00 * c, *tb = tex[s] + q.t10 * c;
                    const float *td = tex[s] + q.t01 * c, *te = tex[s] + q.t11 * c;
                    float du = 0, dv = 0;
                    for (int64_t ch = 0; ch < c; ++ch) {
                        du += gb[ch] * ((1 - q.fy) * (tb[ch] - ta[ch]) + q.fy * (te[ch] - td[ch]));
                        dv += gb[ch] * ((1 - q.fx) * (td[ch] - ta[ch]) + q.fx * (te[ch] - tb[ch]));
                    }
                    pguv[2 * b] += w * float(size[s]) * du;
                    pguv[2 * b + 1] += w * float(size[s]) * dv;
                }
            }
        }
        grads[L] = guv;
        return grads;
    }
};

}  // namespace

torch::Tensor trilinearLookup(const std::vector<torch::Tensor>& levels, const torch::Tensor& uv,
                              const torch::Tensor& level) {
    TORCH_CHECK(!levels.empty(), "trilinearLookup: no levels");
    TORCH_CHECK(uv.dim() == 2 && uv.size(1) == 2 && uv.scalar_type() == torch::kFloat && uv.is_contiguous(),
                "trilinearLookup: uv must be a contiguous float [B, 2] tensor");
    TORCH_CHECK(level.dim() == 1 && level.size(0) == uv.size(0) && level.scalar_type() == torch::kFloat &&
                    level.is_contiguous(),
                "trilinearLookup: level must be a contiguous float [B] tensor");
    for (const auto& t : levels)
        TORCH_CHECK(t.dim() == 2 && t.size(1) == levels[0].size(1) && t.is_contiguous() &&
                        t.scalar_type() == torch::kFloat,
                    "trilinearLookup: levels must be contiguous float [N*N, c] tensors");
    return TrilinearLookup::apply(at::TensorList(levels), uv, level)[0];
}

}  // namespace neumip::train
