#include "train/bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include <fmt/format.h>
#include <torch/torch.h>

#include "render/timing.h"
#include "train/batch.h"
#include "train/fused_mlp.h"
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

    // Two copies of the model, the networks fused (train/fused_mlp.h) and as torch modules, run
    // in alternating blocks of steps so that both see the same machine load.
    struct Arm {
        const char* networks;
        NeuMipModel model;
        torch::optim::Adam adam;
        Arm(const char* networks, ModelOptions m, const TrainOptions& o)
            : networks(networks), model(m, o.seed, o.initStddev),
              adam(model.parameters(), torch::optim::AdamOptions(o.learningRate)) {}
    };
    ModelOptions fusedOptions = m, torchOptions = m;
    fusedOptions.fusedMlp = true;
    torchOptions.fusedMlp = false;
    Arm arms[2] = {{"fused", fusedOptions, options}, {"torch", torchOptions, options}};
    Batch batch(options.batch);
    const LevelSampler levels(t.levels, options.levelDecay);  // the trainer's draw
    // Per step of each arm: total, and its parts (draw the batch, forward + loss, backward, Adam).
    struct Times {
        std::vector<double> ms, draw, fwd, bwd, opt;
    };
    auto phase = [&](const char* name, bool curriculum) {
        // Once per phase, as in a run: freezing every step would also drop the frozen T_off's
        // derived levels each step (NeuMipModel::offsetLevels keeps them while frozen).
        for (Arm& arm : arms) {
            arm.model.offsetBlurSigma = curriculum ? 4.0 : 0.0;
            arm.model.pyramidBlurSigma = curriculum && options.pyramidCurriculum ? 4.0 : 0.0;
            if (!curriculum) arm.model.setOffsetFrozen(true);
        }
        Times times[2];
        using Clock = std::chrono::steady_clock;
        auto since = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
        constexpr int kBlock = 5;
        for (int k = 0; k < steps + 2 * kBlock; ++k) {
            Arm& arm = arms[(k / kBlock) % 2];
            Times& tm = times[(k / kBlock) % 2];
            NeuMipModel& model = arm.model;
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
            arm.adam.step();
            const double dt = since(start);
            if (k >= 2 * kBlock) {  // the first block of each arm allocates Adam's state
                tm.ms.push_back(dt);
                tm.draw.push_back(tDraw);
                tm.fwd.push_back(tFwd - tDraw);
                tm.bwd.push_back(tBwd - tFwd);
                tm.opt.push_back(dt - tBwd);
            }
        }
        for (int a = 0; a < 2; ++a) {
            const Times& tm = times[a];
            if (tm.ms.empty()) continue;
            const double ms = median(tm.ms);
            std::printf("%-28s %-5s batch %d, %d threads: median %.1f ms/step (min %.1f) = %.0f k samples/s; parts: "
                        "draw %.1f, forward %.1f, backward %.1f, adam %.1f ms\n",
                        name, arms[a].networks, options.batch, options.threads, ms,
                        *std::min_element(tm.ms.begin(), tm.ms.end()), options.batch / ms, median(tm.draw),
                        median(tm.fwd), median(tm.bwd), median(tm.opt));
        }
        std::printf("%-28s fused / torch step time: %.2f\n", name, median(times[0].ms) / median(times[1].ms));
        std::fflush(stdout);
    };
    std::printf("model: R %d, L %d, c %d, offset %s (c_off %d, %d x %d), decoder %d x %d\n", m.resolution, m.levels,
                m.channels, m.offset ? "on" : "off", m.offsetChannels, m.offsetDepth(), m.offsetWidth(), m.layers, m.hidden);
    if (m.offset) phase("curriculum (offset blur on)", true);
    phase(m.offset ? "after curriculum" : "no offset", false);

    // The decoder alone, forward and backward at the batch size: the fused operation against
    // torch's modules, alternating.
    {
        torch::manual_seed(1);
        const int inputs = m.decoderLayout.inputs(m.channels);
        torch::nn::Sequential net;
        std::vector<torch::Tensor> weights, biases;
        for (int k = 0, width = inputs; k < m.layers; ++k, width = m.hidden) {
            torch::nn::Linear l(width, k + 1 == m.layers ? 6 : m.hidden);
            net->push_back(l);
            if (k + 1 < m.layers) net->push_back(torch::nn::ReLU());
            weights.push_back(l->weight);
            biases.push_back(l->bias);
        }
        auto x = torch::randn({options.batch, inputs}).requires_grad_(true);
        std::vector<double> fused, plain;
        for (int k = 0; k < steps + 2; ++k)
            for (bool f : {true, false}) {
                const auto start = std::chrono::steady_clock::now();
                (f ? fusedMlp(x, weights, biases) : net->forward(x)).sum().backward();
                const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                if (k >= 2) (f ? fused : plain).push_back(ms);
            }
        std::printf("decoder %d -> %d x %d -> 6, batch %d, fwd+bwd: fused %.2f ms, torch %.2f ms (medians)\n", inputs,
                    m.layers, m.hidden, options.batch, median(fused), median(plain));
    }

    // The curriculum's periodic blur of one level-0 texture, forward and backward, its four
    // computations alternating (train/latent_blur.h; the model's is direct), at the σ the
    // curriculum passes through.
    for (double sigma : {8.0, 4.0, 2.0, 1.0}) {
        auto texture = torch::randn({int64_t(m.resolution) * m.resolution, m.channels}).requires_grad_(true);
        const BlurMethod methods[4] = {BlurMethod::Direct, BlurMethod::Banded, BlurMethod::Fft, BlurMethod::Dense};
        std::vector<double> ms[4];
        for (int k = 0; k < steps + 2; ++k)
            for (int b = 0; b < 4; ++b) {
                const auto start = std::chrono::steady_clock::now();
                periodicBlur(texture, m.resolution, sigma, methods[b]).sum().backward();
                const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                if (k >= 2) ms[b].push_back(t);
            }
        std::printf("blur %dx%dx%d, sigma %-4g fwd+bwd: direct %.2f ms, banded %.2f ms, fft %.2f ms, dense %.2f ms (medians)\n",
                    m.resolution, m.resolution, m.channels, sigma, median(ms[0]), median(ms[1]), median(ms[2]), median(ms[3]));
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
