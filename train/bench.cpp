#include "train/bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include <fmt/format.h>
#include <torch/torch.h>

#include "render/timing.h"
#include "train/batch.h"
#include "train/model.h"
#include "train/threads.h"

namespace neumip::train {

void runBenchmark(const TrainOptions& options, int steps, bool keepMemory) {
    setThreads(options.threads);
    if (keepMemory) keepFreedMemory();
    const ModelOptions& m = options.model;
    LevelTargets t;
    t.resolution = m.resolution;
    t.levels = m.levels;
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int p = 0; p < 8; ++p) {
        const float a = 6.2831853f * unit(rng), b = 6.2831853f * unit(rng), ri = 0.9f * unit(rng), ro = 0.9f * unit(rng);
        t.wi.push_back({ri * std::cos(a), ri * std::sin(a), std::sqrt(1 - ri * ri)});
        t.wo.push_back({ro * std::cos(b), ro * std::sin(b), std::sqrt(1 - ro * ro)});
    }
    t.rgb.resize(size_t(t.pairCount()) * m.levels * m.resolution * m.resolution * 3);
    for (float& v : t.rgb) v = unit(rng);

    NeuMipModel model(m, options.seed, options.initStddev);
    torch::optim::Adam adam(model.parameters(), torch::optim::AdamOptions(options.learningRate));
    Batch batch(options.batch);
    const LevelSampler levels(t.levels, options.levelDecay);  // the trainer's draw
    auto phase = [&](const char* name, bool curriculum) {
        model.offsetBlurSigma = curriculum ? 4.0 : 0.0;
        model.pyramidBlurSigma = curriculum && options.pyramidCurriculum ? 4.0 : 0.0;
        if (!curriculum) model.setOffsetFrozen(true);
        // Per step: total, and its parts (draw the batch, forward + loss, backward, Adam).
        std::vector<double> ms, draw, fwd, bwd, opt;
        using Clock = std::chrono::steady_clock;
        auto since = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
        for (int k = 0; k < steps + 2; ++k) {
            const auto start = Clock::now();
            drawBatch(batch, t, options.seed, k, levels);
            const double tDraw = since(start);
            model.zero_grad(true);
            auto d = model.forward(batch.q) - batch.target;
            auto loss = d.abs().mean();
            loss.item<float>();
            const double tFwd = since(start);
            loss.backward();
            const double tBwd = since(start);
            adam.step();
            const double dt = since(start);
            if (k >= 2) {  // the first steps allocate Adam's state
                ms.push_back(dt);
                draw.push_back(tDraw);
                fwd.push_back(tFwd - tDraw);
                bwd.push_back(tBwd - tFwd);
                opt.push_back(dt - tBwd);
            }
        }
        const double m = median(ms);
        std::printf("%-28s batch %d, %d threads: median %.1f ms/step (min %.1f) = %.0f k samples/s; parts: draw %.1f, "
                    "forward %.1f, backward %.1f, adam %.1f ms\n",
                    name, options.batch, options.threads, m, *std::min_element(ms.begin(), ms.end()),
                    options.batch / m, median(draw), median(fwd), median(bwd), median(opt));
        std::fflush(stdout);
    };
    std::printf("model: R %d, L %d, c %d, offset %s (c_off %d, %d x %d), decoder %d x %d\n", m.resolution, m.levels,
                m.channels, m.offset ? "on" : "off", m.offsetChannels, m.offsetDepth(), m.offsetWidth(), m.layers, m.hidden);
    if (m.offset) phase("curriculum (offset blur on)", true);
    phase(m.offset ? "after curriculum" : "no offset", false);

    // The curriculum's periodic blur of one level-0 texture, forward and backward: the banded
    // product against the dense circulant, alternating, at the σ the curriculum passes through.
    for (double sigma : {8.0, 4.0, 2.0, 1.0}) {
        auto texture = torch::randn({int64_t(m.resolution) * m.resolution, m.channels}).requires_grad_(true);
        std::vector<double> banded, dense;
        for (int k = 0; k < steps + 2; ++k)
            for (bool b : {true, false}) {
                const auto start = std::chrono::steady_clock::now();
                periodicBlur(texture, m.resolution, sigma, b).sum().backward();
                const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                if (k >= 2) (b ? banded : dense).push_back(ms);
            }
        std::printf("blur %dx%dx%d, sigma %-4g fwd+bwd: banded %.2f ms, dense %.2f ms (medians)\n", m.resolution,
                    m.resolution, m.channels, sigma, median(banded), median(dense));
    }

    // Drawing a batch from a query dataset of the shipped size (128 buffers per level): random
    // reads over ~0.5 GB, which the image-kind draw above does not show (the values do not matter).
    LevelQueries queries;
    for (int s = 0; s < m.levels; ++s)
        queries.perLevel.emplace_back(size_t(128) * (m.resolution >> s) * (m.resolution >> s) * kQueryValues, 0.5f);
    std::vector<double> draw;
    for (int k = 0; k < steps + 2; ++k) {
        const auto start = std::chrono::steady_clock::now();
        drawQueryBatch(batch, queries, options.seed, k, levels);
        if (k >= 2) draw.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::printf("%-28s batch %d: median %.2f ms (min %.2f)\n", "draw from queries", options.batch, median(draw),
                *std::min_element(draw.begin(), draw.end()));
}

}  // namespace neumip::train
