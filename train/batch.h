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

// Raw pointers into a Batch's tensors: filling 2^14 samples through data_ptr() calls (five per
// sample, each with its checks) took a quarter of a training step.
struct BatchWriter {
    float *uv, *level, *wi, *wo, *target;
    void set(int64_t b, int row, int column, int s, const LevelTargets& t, int pair) const {
        const int R = t.resolution;
        uv[2 * b] = (float(column) + 0.5f) / float(R);
        uv[2 * b + 1] = 1.0f - (float(row) + 0.5f) / float(R);  // file rows are top first (docs/conventions.md)
        level[b] = float(s);                                    // pyramidLevel(σ0 · 2^s) = s
        const glm::vec3 i = t.wi[pair], o = t.wo[pair];
        wi[3 * b] = i.x, wi[3 * b + 1] = i.y, wi[3 * b + 2] = i.z;
        wo[3 * b] = o.x, wo[3 * b + 1] = o.y, wo[3 * b + 2] = o.z;
        const float* rgb = t.at(pair, s, row, column);
        target[3 * b] = rgb[0], target[3 * b + 1] = rgb[1], target[3 * b + 2] = rgb[2];
    }
    // Sample b from a query dataset's sample v (u, v, ωi, ωo, RGB) at level s.
    void setQuery(int64_t b, const float* v, int s) const {
        uv[2 * b] = v[0], uv[2 * b + 1] = v[1];
        level[b] = float(s);
        wi[3 * b] = v[2], wi[3 * b + 1] = v[3], wi[3 * b + 2] = v[4];
        wo[3 * b] = v[5], wo[3 * b + 1] = v[6], wo[3 * b + 2] = v[7];
        target[3 * b] = v[8], target[3 * b + 1] = v[9], target[3 * b + 2] = v[10];
    }
};

// Queries and targets in preallocated tensors, refilled in place (fresh allocations are slow here).
struct Batch {
    QueryBatch q;
    torch::Tensor target;
    explicit Batch(int64_t n)
        : q{torch::empty({n, 2}), torch::empty({n}), torch::empty({n, 3}), torch::empty({n, 3})},
          target(torch::empty({n, 3})) {}
    int64_t size() const { return target.size(0); }
    BatchWriter writer() {
        return {q.uv.data_ptr<float>(), q.level.data_ptr<float>(), q.wi.data_ptr<float>(), q.wo.data_ptr<float>(),
                target.data_ptr<float>()};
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
// (seed, step), so a resumed run draws what the uninterrupted one would have. `first` > 0 fills
// `batch` with the samples [first, first + batch.size()) of that draw: a worker's share
// (WorkerGroup), so the workers together train on the batch one process would.
inline void drawBatch(Batch& batch, const LevelTargets& t, uint64_t seed, int64_t step, const LevelSampler& levels,
                      int64_t first = 0) {
    std::mt19937_64 rng(splitmix64(seed ^ splitmix64(uint64_t(step))));
    rng.discard(2 * uint64_t(first));  // two numbers per sample
    const int P = t.pairCount(), R = t.resolution;
    const BatchWriter out = batch.writer();
    for (int64_t b = 0; b < batch.size(); ++b) {
        const uint64_t x = rng();
        const int pair = int((x >> 32) % uint64_t(P));
        const int level = levels(x);
        const uint64_t y = rng();
        out.set(b, int((y >> 32) % uint64_t(R)), int((y & 0xffffffff) % uint64_t(R)), level, t, pair);
    }
}

// The same for a query dataset: a level (LevelSampler), then a sample of that level.
inline void drawQueryBatch(Batch& batch, const LevelQueries& queries, uint64_t seed, int64_t step, const LevelSampler& levels,
                           int64_t first = 0) {
    std::mt19937_64 rng(splitmix64(seed ^ splitmix64(uint64_t(step))));
    rng.discard(uint64_t(first));  // one number per sample
    const BatchWriter out = batch.writer();
    for (int64_t b = 0; b < batch.size(); ++b) {
        const uint64_t x = rng();
        const int level = levels(x);
        out.setQuery(b, queries.at(level, int64_t((x >> 16) % uint64_t(queries.count(level)))), level);
    }
}

}  // namespace neumip::train
