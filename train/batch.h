#pragma once
// Training queries and their targets, drawn from the level targets of a dataset.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <torch/torch.h>

#include "imaging/splitmix64.h"
#include "train/dataset.h"
#include "train/model.h"

namespace neumip::train {

// Queries and targets in preallocated tensors, refilled in place (fresh allocations are slow here).
struct Batch {
    QueryBatch q;
    torch::Tensor target;
    explicit Batch(int64_t n)
        : q{torch::empty({n, 2}), torch::empty({n}), torch::empty({n, 3}), torch::empty({n, 3})},
          target(torch::empty({n, 3})) {}
    int64_t size() const { return target.size(0); }
    void set(int64_t b, int row, int column, int level, const LevelTargets& t, int pair) {
        const int R = t.resolution;
        float* uv = q.uv.data_ptr<float>() + 2 * b;
        uv[0] = (float(column) + 0.5f) / float(R);
        uv[1] = 1.0f - (float(row) + 0.5f) / float(R);  // file rows are top first (docs/conventions.md)
        q.level.data_ptr<float>()[b] = float(level);      // pyramidLevel(σ0 · 2^s) = s
        const glm::vec3 wi = t.wi[pair], wo = t.wo[pair];
        float* pwi = q.wi.data_ptr<float>() + 3 * b;
        pwi[0] = wi.x, pwi[1] = wi.y, pwi[2] = wi.z;
        float* pwo = q.wo.data_ptr<float>() + 3 * b;
        pwo[0] = wo.x, pwo[1] = wo.y, pwo[2] = wo.z;
        const float* rgb = t.at(pair, level, row, column);
        float* out = target.data_ptr<float>() + 3 * b;
        out[0] = rgb[0], out[1] = rgb[1], out[2] = rgb[2];
    }
    // Sample b from a query dataset's sample v (u, v, ωi, ωo, RGB) at `level`.
    void setQuery(int64_t b, const float* v, int level) {
        float* uv = q.uv.data_ptr<float>() + 2 * b;
        uv[0] = v[0], uv[1] = v[1];
        q.level.data_ptr<float>()[b] = float(level);
        float* pwi = q.wi.data_ptr<float>() + 3 * b;
        pwi[0] = v[2], pwi[1] = v[3], pwi[2] = v[4];
        float* pwo = q.wo.data_ptr<float>() + 3 * b;
        pwo[0] = v[5], pwo[1] = v[6], pwo[2] = v[7];
        float* out = target.data_ptr<float>() + 3 * b;
        out[0] = v[8], out[1] = v[9], out[2] = v[10];
    }
};

// The level of a training sample from 16 random bits: P(s) proportional to 2^(-decay s) over
// the L levels. decay 0 is uniform (and draws exactly as before the option existed); decay 2
// weighs each level by its texel count, like training on whole query buffers of R/2^s pixels.
class LevelSampler {
public:
    LevelSampler(int levels, double decay) : levels_(levels), decay_(decay) {
        double total = 0.0;
        for (int s = 0; s < levels; ++s) total += std::exp2(-decay * s);
        double sum = 0.0;
        for (int s = 0; s + 1 < levels; ++s) {
            sum += std::exp2(-decay * s) / total;
            cdf_.push_back(uint32_t(std::lround(sum * 65536.0)));
        }
    }
    int operator()(uint64_t bits) const {
        const uint32_t u = uint32_t(bits & 0xffff);
        if (decay_ == 0.0) return int(u % uint32_t(levels_));
        int s = 0;
        while (s < int(cdf_.size()) && u >= cdf_[size_t(s)]) ++s;
        return s;
    }
    double probability(int s) const {  // of level s
        const double lo = s == 0 ? 0.0 : cdf_[size_t(s - 1)], hi = s + 1 < levels_ ? cdf_[size_t(s)] : 65536.0;
        return decay_ == 0.0 ? 1.0 / levels_ : (hi - lo) / 65536.0;
    }

private:
    int levels_;
    double decay_;
    std::vector<uint32_t> cdf_;  // of the first L - 1 levels, in 1/65536
};

// The batch of step `step`: pair, level (LevelSampler), pixel, from a stream seeded by
// (seed, step), so a resumed run draws what the uninterrupted one would have.
inline void drawBatch(Batch& batch, const LevelTargets& t, uint64_t seed, int64_t step, const LevelSampler& levels) {
    std::mt19937_64 rng(splitmix64(seed ^ splitmix64(uint64_t(step))));
    const int P = t.pairCount(), R = t.resolution;
    for (int64_t b = 0; b < batch.size(); ++b) {
        const uint64_t x = rng();
        const int pair = int((x >> 32) % uint64_t(P));
        const int level = levels(x);
        const uint64_t y = rng();
        batch.set(b, int((y >> 32) % uint64_t(R)), int((y & 0xffffffff) % uint64_t(R)), level, t, pair);
    }
}

// The same for a query dataset: a level (LevelSampler), then a sample of that level.
inline void drawQueryBatch(Batch& batch, const LevelQueries& queries, uint64_t seed, int64_t step, const LevelSampler& levels) {
    std::mt19937_64 rng(splitmix64(seed ^ splitmix64(uint64_t(step))));
    for (int64_t b = 0; b < batch.size(); ++b) {
        const uint64_t x = rng();
        const int level = levels(x);
        batch.setQuery(b, queries.at(level, int64_t((x >> 16) % uint64_t(queries.count(level)))), level);
    }
}

}  // namespace neumip::train
