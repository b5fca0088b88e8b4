#include "train/bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include <fmt/format.h>
#include <torch/torch.h>

#include "train/batch.h"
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
    auto phase = [&](const char* name, bool curriculum) {
        model.offsetBlurSigma = curriculum ? 4.0 : 0.0;
        if (!curriculum) model.setOffsetFrozen(true);
        std::vector<double> ms;
        for (int k = 0; k < steps + 2; ++k) {
            const auto start = std::chrono::steady_clock::now();
            drawBatch(batch, t, options.seed, k);
            model.zero_grad(true);
            auto d = model.forward(batch.q) - batch.target;
            auto loss = d.abs().mean();
            loss.backward();
            adam.step();
            const double dt = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            if (k >= 2) ms.push_back(dt);  // the first steps allocate Adam's state
        }
        std::sort(ms.begin(), ms.end());
        const double median = ms[ms.size() / 2];
        std::printf("%-28s batch %d, %d threads: median %.1f ms/step (min %.1f, max %.1f) = %.0f k samples/s\n", name,
                    options.batch, options.threads, median, ms.front(), ms.back(), options.batch / median);
        std::fflush(stdout);
    };
    std::printf("model: R %d, L %d, c %d, offset %s (c_off %d), %d x %d MLPs\n", m.resolution, m.levels, m.channels,
                m.offset ? "on" : "off", m.offsetChannels, m.layers, m.hidden);
    if (m.offset) phase("curriculum (offset blur on)", true);
    phase(m.offset ? "after curriculum" : "no offset", false);
}

}  // namespace neumip::train
