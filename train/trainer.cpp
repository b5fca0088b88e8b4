#include "train/trainer.h"

#include <dlfcn.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "material/material.h"
#include "material/texture_io.h"
#include "train/batch.h"
#include "train/checkpoint.h"
#include "train/dataset.h"
#include "train/loss.h"
#include "train/model.h"
#include "train/parameter_average.h"
#include "train/progress.h"
#include "train/target_blur.h"
#include "train/threads.h"
#include "train/workers.h"

namespace neumip::train {
namespace {

std::atomic<bool> stopRequested{false};

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double psnrOf(double mse) { return mse > 0 ? 10.0 * std::log10(1.0 / mse) : 99.0; }

// Squared errors per level, linear and in log space (log1p, the HDR-fair measure), summed over
// batches.
struct LevelErrors {
    std::vector<double> sse, logSse, count;
    explicit LevelErrors(int levels) : sse(levels, 0.0), logSse(levels, 0.0), count(levels, 0.0) {}
    void add(NeuMipModel& model, const Batch& batch) {
        torch::NoGradGuard guard;
        auto y = model.forward(batch.q);
        auto e = (y - batch.target).square().sum(1).contiguous();
        auto le = (torch::log1p(torch::clamp_min(y, 0.0)) - torch::log1p(torch::clamp_min(batch.target, 0.0)))
                      .square().sum(1).contiguous();
        const float* pe = e.data_ptr<float>();
        const float* ple = le.data_ptr<float>();
        const float* pl = batch.q.level.data_ptr<float>();
        for (int64_t b = 0; b < batch.size(); ++b) {
            const int s = int(pl[b]);
            sse[s] += pe[b];
            logSse[s] += ple[b];
            count[s] += 3;
        }
    }
    std::vector<double> mse() const {
        std::vector<double> out;
        for (size_t s = 0; s < sse.size(); ++s) out.push_back(sse[s] / std::max(1.0, count[s]));
        return out;
    }
    std::vector<double> psnr() const {
        std::vector<double> out;
        for (double m : mse()) out.push_back(psnrOf(m));
        return out;
    }
    std::vector<double> logRmse() const {
        std::vector<double> out;
        for (size_t s = 0; s < sse.size(); ++s) out.push_back(std::sqrt(logSse[s] / std::max(1.0, count[s])));
        return out;
    }
};

// A fixed, seeded subset of held-out samples, the same levels mix for each level, watched during
// training (the full held-out set is measured at the end).
struct WatchedSet {
    std::vector<Batch> chunks;
};

WatchedSet makeWatchedSet(const LevelTargets& v, int perLevel, uint64_t seed) {
    WatchedSet w;
    std::mt19937_64 rng(splitmix64(seed ^ 0x76616c6964ull));
    const int64_t total = int64_t(perLevel) * v.levels, chunk = 1 << 16;
    for (int64_t start = 0; start < total; start += chunk) {
        Batch b(std::min(chunk, total - start));
        const BatchWriter out = b.writer();
        for (int64_t k = 0; k < b.size(); ++k) {
            const int level = int((start + k) / perLevel);
            const int pair = int(rng() % uint64_t(v.pairCount()));
            out.set(k, int(rng() % uint64_t(v.resolution)), int(rng() % uint64_t(v.resolution)), level, v, pair);
        }
        w.chunks.push_back(std::move(b));
    }
    return w;
}

std::vector<double> validateWatched(NeuMipModel& model, WatchedSet& w, int levels) {
    LevelErrors errors(levels);
    for (const Batch& b : w.chunks) errors.add(model, b);
    return errors.psnr();
}

// Every pixel of the first `maxPairs` pairs of `v` at every level.
LevelErrors errorsOnPairs(NeuMipModel& model, const LevelTargets& v, int maxPairs) {
    const int R = v.resolution, L = v.levels;
    LevelErrors errors(L);
    Batch b(int64_t(R) * R);
    for (int pair = 0; pair < std::min(maxPairs, v.pairCount()); ++pair)
        for (int s = 0; s < L; ++s) {
            const BatchWriter out = b.writer();
            for (int r = 0; r < R; ++r)
                for (int i = 0; i < R; ++i) out.set(int64_t(r) * R + i, r, i, s, v, pair);
            errors.add(model, b);
        }
    return errors;
}

// The first min(uniform samples, maxPerLevel) queries of each level.
LevelErrors errorsOnQueries(NeuMipModel& model, const LevelQueries& queries, int64_t maxPerLevel) {
    LevelErrors errors(queries.levels());
    const int64_t chunk = 1 << 16;
    for (int s = 0; s < queries.levels(); ++s) {
        const int64_t n = std::min(queries.uniformCount(s), maxPerLevel);
        for (int64_t start = 0; start < n; start += chunk) {
            Batch batch(std::min(chunk, n - start));
            const BatchWriter out = batch.writer();
            for (int64_t k = 0; k < batch.size(); ++k) out.setQuery(k, queries.at(s, start + k), s);
            errors.add(model, batch);
        }
    }
    return errors;
}

// The error on training data measured like the held-out one: as many samples per level as
// `pairs` held-out images have (the first ones of a query dataset's levels, or the first
// `pairs` training images). A query dataset's mirror- and grazing-sampled buffers are left out:
// they are not drawn like the held-out pairs.
LevelErrors errorsOnTrainingData(NeuMipModel& model, const DatasetTargets& targets, int pairs) {
    if (!targets.hasQueries()) return errorsOnPairs(model, targets.train, pairs);
    const int R = targets.validation.resolution;
    return errorsOnQueries(model, targets.queries, int64_t(pairs) * R * R);
}

// material.json's training.validation: the held-out pairs per level, the training samples
// measured alike, and a version-3 query dataset's held-out buffers, drawn like the uniform
// training buffers, so train - held_out_queries is the overfitting gap on one distribution.
nlohmann::json validationOf(NeuMipModel& model, const DatasetTargets& targets) {
    const int pairs = targets.validation.pairCount();
    const LevelErrors heldOut = errorsOnPairs(model, targets.validation, pairs);
    const LevelErrors onTraining = errorsOnTrainingData(model, targets, pairs);
    nlohmann::json v = {{"pairs", pairs},
                        {"measure", "PSNR in dB (peak 1, linear RGB) of the mean squared error over every pixel of "
                                    "every held-out direction pair, per pyramid level, of the exported half-float file"},
                        {"psnr_db", heldOut.psnr()},
                        {"mse", heldOut.mse()},
                        {"log_rmse", heldOut.logRmse()},
                        {"log_rmse_measure", "RMS of log(1 + M) - log(1 + target) over the same pixels"},
                        {"train_psnr_db", onTraining.psnr()},
                        {"train_measure", "the same PSNR on as many training samples per level (the first ones)"}};
    if (targets.hasHeldOutQueries()) {
        const int R = targets.validation.resolution;
        const LevelErrors queries = errorsOnQueries(model, targets.heldOutQueries, int64_t(pairs) * R * R);
        v["held_out_queries"] = {{"buffers", targets.heldOutQueries.buffers},
                                 {"psnr_db", queries.psnr()},
                                 {"log_rmse", queries.logRmse()},
                                 {"measure", "the same PSNR on as many held-out queries per level (the first ones), drawn "
                                             "like the uniform training buffers; train_psnr_db minus this is the "
                                             "train / held-out gap"}};
    }
    return v;
}

double mean(const std::vector<double>& x) {
    double s = 0;
    for (double v : x) s += v;
    return x.empty() ? 0.0 : s / double(x.size());
}

std::string decoderInputsName(const DecoderLayout& layout) {
    std::string names;
    for (DirectionInput d : layout.directions) {
        if (!names.empty()) names += ',';
        names += layout::directionInputName(d);
    }
    return names;
}

std::string runConfig(const TrainOptions& o, const Dataset& d) {
    const ModelOptions& m = o.model;
    return fmt::format(
        "dataset={} R={} L={} c={} offset={} c_off={} L_off={} hidden={} offset_hidden={} layers={} offset_layers={} iterations={} batch={} lr={} "
        "final_lr={} decay={} loss={} seed={} blur={}..{} curriculum={} init={} decoder_inputs={} cosine_factored={} "
        "latent_lr_scale={} pyramid_curriculum={} level_decay={} init_features={} init_feature_scale={} offset_steps={} direction_scale={} min_cos={}{}{}{}{}",
        d.folder.string(), m.resolution, m.levels, m.channels, m.offset, m.offsetChannels, m.offsetLevels, m.hidden,
        m.offsetWidth(), m.layers, m.offsetDepth(), o.iterations, o.batch, o.learningRate, o.finalLearningRate, o.decayFraction, lossName(o.loss), o.seed,
        o.blurStart, o.blurEnd, o.curriculumFraction, o.initStddev, decoderInputsName(m.decoderLayout),
        m.decoderLayout.cosineFactored, o.latentLearningRateScale, o.pyramidCurriculum, o.levelDecay, o.initFeatures.string(),
        o.initFeatureScale, m.offsetSteps, m.directionScale, m.minCos,
        // Named only when set, so checkpoints written before the knee existed still resume.
        o.logKnee != 1.0 ? fmt::format(" log_knee={}", o.logKnee) : std::string(),
        o.averageDecay > 0 ? fmt::format(" average_decay={}", o.averageDecay) : std::string(),
        o.bakePyramidBlur ? std::string(" bake_pyramid_blur=1") : std::string(),
        m.marchSamples > 0 ? fmt::format(" march={}/{}", m.marchSamples, m.marchDepth) : std::string(),
        // One scale is named as before the list existed, so those checkpoints still resume.
        m.decoderLayout.lightRead ? fmt::format(" light_read={},{}", fmt::join(m.decoderLayout.lightRead->scales, "/"),
                                                m.decoderLayout.lightRead->minCos)
                                  : std::string());
}

// Schedules, as functions of the run's progress f in [0, 1]: the step fraction, or with
// --max-minutes the larger of the step and the time fractions (so a slow or busy machine still
// completes the curriculum and the decay inside its time budget). Deterministic when the step
// budget binds, so --resume reproduces them.
double progressOf(const TrainOptions& o, int64_t step, double seconds) {
    double f = double(step) / double(o.iterations);
    if (o.maxMinutes > 0) f = std::max(f, seconds / (o.maxMinutes * 60));
    return std::min(f, 1.0);
}
double learningRateAt(const TrainOptions& o, double f) {
    const double start = 1.0 - o.decayFraction;
    if (f <= start || o.decayFraction <= 0) return o.learningRate;
    return o.learningRate * std::pow(o.finalLearningRate / o.learningRate, std::min(1.0, (f - start) / o.decayFraction));
}

// Group 0: the latent textures, group 1: the networks (makeOptimizer).
void setLearningRate(torch::optim::Adam& adam, double lr, double latentScale) {
    auto& groups = adam.param_groups();
    for (size_t g = 0; g < groups.size(); ++g)
        static_cast<torch::optim::AdamOptions&>(groups[g].options()).lr(g == 0 ? lr * latentScale : lr);
}

torch::optim::Adam makeOptimizer(NeuMipModel& model, double lr) {
    std::vector<torch::optim::OptimizerParamGroup> groups;
    groups.emplace_back(model.latentParameters(), std::make_unique<torch::optim::AdamOptions>(lr));
    groups.emplace_back(model.networkParameters(), std::make_unique<torch::optim::AdamOptions>(lr));
    return torch::optim::Adam(std::move(groups), torch::optim::AdamOptions(lr));
}

void onInterrupt(int) { stopRequested = true; }

}  // namespace

double blurSigmaAt(const TrainOptions& o, double f) {
    if (o.curriculumFraction <= 0 || o.blurStart <= 0) return 0.0;
    return o.blurStart * std::pow(o.blurEnd / o.blurStart, std::min(1.0, f / o.curriculumFraction));
}

const char* stopReasonName(StopReason reason) {
    switch (reason) {
        case StopReason::Completed: return "completed";
        case StopReason::TimeLimit: return "time limit";
        case StopReason::Interrupted: return "interrupted";
        case StopReason::NonFinite: return "non-finite loss";
    }
    return "?";
}

void requestStop() { stopRequested = true; }

TrainResult train(const TrainOptions& optionsIn) {
    TrainOptions o = optionsIn;
    stopRequested = false;
    setThreads(o.threads);
    keepFreedMemory();
    const Dataset dataset = readDataset(o.dataset);
    const std::string datasetFile = (dataset.folder / "dataset.json").string();
    if (o.requiredResolution && *o.requiredResolution != dataset.resolution)
        throw DatasetError(fmt::format("{}: \"resolution\" is {}, but --resolution {} was asked for", datasetFile,
                                       dataset.resolution, *o.requiredResolution));
    if (o.requiredBaseRadius && std::abs(*o.requiredBaseRadius - dataset.baseRadius) > 1e-6f)
        throw DatasetError(fmt::format("{}: \"base_radius\" (σ0) is {}, but --base-radius {} was asked for",
                                       datasetFile, dataset.baseRadius, *o.requiredBaseRadius));
    o.model.resolution = dataset.resolution;
    if ((dataset.resolution >> (o.model.levels - 1)) < 1)
        throw DatasetError(fmt::format("{}: resolution {} has only {} levels, --levels {} was asked for", datasetFile,
                                       dataset.resolution, int(std::log2(dataset.resolution)) + 1, o.model.levels));
    o.model.offsetLevels = std::clamp(o.model.offsetLevels, 1, o.model.levels);
    if (o.name.empty()) o.name = dataset.name;
    if (o.checkpoint.empty()) o.checkpoint = o.out.string() + ".ckpt";
    if (o.log.empty()) o.log = o.out.string() + ".csv";
    const int L = o.model.levels;

    ProgressPrinter printer(o.quiet);
    auto say = [&](const std::string& text) {
        if (!o.quiet) std::fprintf(stderr, "%s\n", text.c_str());
    };
    const auto prepStart = Clock::now();
    say(fmt::format("{}: {} pairs at {}x{}, sigma0 {}; building {} level targets", dataset.folder.string(),
                    dataset.pairs.size(), dataset.resolution, dataset.resolution, dataset.baseRadius, L));
    const DatasetTargets targets = buildTargets(dataset, L, std::max(1, o.threads), circulantPeriodicBlur);
    if (targets.hasQueries())
        say(fmt::format("targets ready in {:.1f} s: {} query buffers per level ({} not uniform), {} validation pairs",
                        secondsSince(prepStart), dataset.buffers, dataset.nonUniformBuffers, targets.validation.pairCount()));
    else
        say(fmt::format("targets ready in {:.1f} s: {} train, {} validation pairs", secondsSince(prepStart),
                        targets.train.pairCount(), targets.validation.pairCount()));

    NeuMipModel model(o.model, o.seed, o.initStddev);
    if (!o.initFeatures.empty()) {
        const std::string what = o.initFeatures.string();
        model.startFromFeatures(readMipmappedExr(o.initFeatures), o.initFeatureScale, what);
    }
    torch::optim::Adam adam = makeOptimizer(model, o.learningRate);
    const std::string config = runConfig(o, dataset);
    CheckpointState state;
    state.config = config;
    if (o.resume) {
        state = loadCheckpoint(o.checkpoint, model, adam, config);
        model.setOffsetFrozen(state.offsetFrozen);
        say(fmt::format("resumed {} at step {} ({} of training)", o.checkpoint.string(), state.step,
                        formatDuration(state.seconds)));
    }

    ParameterAverage average(o.averageDecay);
    const std::vector<torch::Tensor> parameters = model.parameters();
    average.restore(state.average, state.averageFromStep);

    WatchedSet watched = makeWatchedSet(targets.validation, o.validationSamplesPerLevel, o.seed);
    TrainResult result;
    result.initialPsnr = validateWatched(model, watched, L);

    std::ofstream csv;
    const bool append = o.resume && std::filesystem::exists(o.log);
    if (!o.log.parent_path().empty()) std::filesystem::create_directories(o.log.parent_path());
    csv.open(o.log, append ? std::ios::app : std::ios::trunc);
    if (!csv) throw std::runtime_error(fmt::format("{}: cannot write the training log", o.log.string()));
    if (!append) {
        csv << "step,seconds,samples,loss,learning_rate,offset_blur_sigma,val_psnr_mean";
        for (int s = 0; s < L; ++s) csv << ",val_psnr_l" << s;
        csv << "\n";
    }
    auto logRow = [&](int64_t step, double seconds, double loss, const std::vector<double>& psnr) {
        const double f = progressOf(o, step, seconds);
        csv << fmt::format("{},{:.2f},{},{:.6g},{:.6g},{:.4g},{:.4f}", step, seconds, step * int64_t(o.batch), loss,
                           learningRateAt(o, f), model.offsetFrozen() ? 0.0 : blurSigmaAt(o, f), mean(psnr));
        for (double p : psnr) csv << fmt::format(",{:.4f}", p);
        csv << "\n";
        csv.flush();
    };
    if (!o.resume) logRow(0, 0.0, NAN, result.initialPsnr);

    auto previousHandler = std::signal(SIGINT, onInterrupt);
    const LevelSampler levelSampler(L, o.levelDecay);
    int64_t step = state.step;
    double trainingSeconds = state.seconds;
    double lossSum = 0;
    int64_t lossCount = 0;
    std::vector<double> psnr = result.initialPsnr;
    double lastLoss = NAN;
    auto lastValidation = Clock::now(), lastCheckpoint = Clock::now();
    const int64_t sessionStartStep = step;
    const double sessionStartSeconds = trainingSeconds;
    int64_t lastGoodCheckpointStep = -1;
    int64_t frozenAtStep = state.offsetFrozenAtStep;
    bool pyramidBlurBaked = state.pyramidBlurBaked;
    // T_off is frozen, and the pyramid baked, with the curriculum's last blur: --blur-end, or none
    // when it never blurred.
    const double lastCurriculumSigma = blurSigmaAt(o, o.curriculumFraction);
    ProgressState progress;
    progress.iterations = o.iterations;

    auto writeCheckpoint = [&] {
        state.step = step;
        state.seconds = trainingSeconds;
        state.offsetFrozen = model.offsetFrozen();
        state.offsetFrozenAtStep = frozenAtStep;
        state.pyramidBlurBaked = pyramidBlurBaked;
        state.average = average.tensors();
        state.averageFromStep = average.fromStep();
        saveCheckpoint(o.checkpoint, model, adam, state);
        lastGoodCheckpointStep = step;
        lastCheckpoint = Clock::now();
    };

    // Forked here, after everything the workers share is built: each holds the same model, Adam
    // state and dataset (copy-on-write), and only gradients and each step's plan pass between them.
    WorkerGroup workers(o.workers, parameters);
    const bool leader = workers.rank() == 0;
    Batch batch(workers.shareEnd(o.batch) - workers.shareBegin(o.batch));

    result.stop = StopReason::Completed;
    for (;;) {
        StepPlan plan;
        plan.step = step;
        plan.progress = progressOf(o, step, trainingSeconds);
        if (leader) {
            plan.stop = true;
            if (step >= o.iterations) result.stop = StopReason::Completed;
            else if (stopRequested || step == o.interruptAtStep) result.stop = StopReason::Interrupted;
            else if (o.maxMinutes > 0 && trainingSeconds >= o.maxMinutes * 60) result.stop = StopReason::TimeLimit;
            else plan.stop = false;
        }
        plan = workers.sharePlan(plan);
        if (plan.stop) break;
        // This rank's share of the batch; it grows only when a worker was lost.
        const int64_t first = workers.shareBegin(o.batch), share = workers.shareEnd(o.batch) - first;
        if (batch.size() != share) {
            say(fmt::format("neumip-train: {}; training goes on in one process", workers.lostMessage()));
            batch = Batch(share);
        }
        const double f = plan.progress;
        const auto stepStart = Clock::now();
        if (o.model.offset && !model.offsetFrozen()) {
            if (f >= o.curriculumFraction) {
                model.offsetBlurSigma = lastCurriculumSigma;
                model.freezeOffsetTexture();
                frozenAtStep = step;
            } else {
                model.offsetBlurSigma = blurSigmaAt(o, f);
            }
        }
        setLearningRate(adam, learningRateAt(o, f), o.latentLearningRateScale);
        if (o.pyramidCurriculum && o.bakePyramidBlur && !pyramidBlurBaked && f >= o.curriculumFraction) {
            model.bakePyramidBlur(lastCurriculumSigma);
            pyramidBlurBaked = true;
        }
        model.pyramidBlurSigma = o.pyramidCurriculum && f < o.curriculumFraction ? blurSigmaAt(o, f) : 0.0;
        if (targets.hasQueries())
            drawQueryBatch(batch, targets.queries, o.seed, step, levelSampler, first);
        else
            drawBatch(batch, targets.train, o.seed, step, levelSampler, first);
        if (workers.rank() > 0 && step == o.loseWorkerAtStep) workers.exitWorker(1);
        model.zero_grad(true);  // undefined grads: no fill, and a frozen tensor gets no Adam step
        auto loss = trainingLoss(model.forward(batch.q, !usesSignedHead(o.loss)), batch.target, o.loss, o.logKnee);
        loss.backward();
        const double ownLoss = leader && step == o.nonFiniteAtStep ? double(NAN) : loss.item<double>();
        const double value = workers.averageGradients(ownLoss);
        if (!std::isfinite(value)) {
            result.stop = StopReason::NonFinite;
            result.message = fmt::format(
                "the loss became {} at step {}; training stopped. {}", value, step,
                lastGoodCheckpointStep >= 0
                    ? fmt::format("The last good checkpoint is {} (step {}); resume from it with --resume, "
                                  "perhaps with a lower --lr.",
                                  o.checkpoint.string(), lastGoodCheckpointStep)
                    : std::string("No checkpoint was written yet; try a lower --lr."));
            break;
        }
        adam.step();
        ++step;
        if (!leader) continue;
        // The average starts where the curriculum ends: before, the latents are seen blurred.
        if (f >= o.curriculumFraction) average.update(parameters, step - 1);
        lossSum += value;
        ++lossCount;
        lastLoss = value;
        trainingSeconds += secondsSince(stepStart);

        const bool last = step == o.iterations;
        if (last || secondsSince(lastValidation) >= o.validateEverySeconds) {
            psnr = validateWatched(model, watched, L);
            logRow(step, trainingSeconds, lossSum / double(std::max<int64_t>(1, lossCount)), psnr);
            lossSum = 0;
            lossCount = 0;
            lastValidation = Clock::now();
        }
        if (secondsSince(lastCheckpoint) >= o.checkpointEverySeconds) writeCheckpoint();
        const double rate =
            double(step - sessionStartStep) / std::max(1e-9, trainingSeconds - sessionStartSeconds);
        progress.step = step;
        progress.loss = lastLoss;
        progress.validationPsnr = mean(psnr);
        progress.level0Psnr = psnr[0];
        progress.samplesPerSecond = rate * o.batch;
        progress.elapsedSeconds = trainingSeconds;
        progress.fraction = progressOf(o, step, trainingSeconds);
        progress.etaSeconds = double(o.iterations - step) / rate;
        if (o.maxMinutes > 0) progress.etaSeconds = std::min(progress.etaSeconds, o.maxMinutes * 60 - trainingSeconds);
        printer.update(progress, last);
    }
    const bool agree = workers.parametersAgree();
    if (!leader) workers.exitWorker(0);
    if (!agree)
        throw std::runtime_error("the training workers' parameters differ at the end of the run (a bug: report it); "
                                 "nothing was exported, the last checkpoint is " + o.checkpoint.string());
    printer.finish();
    std::signal(SIGINT, previousHandler);
    result.steps = step;
    result.trainingSeconds = trainingSeconds;

    if (result.stop == StopReason::NonFinite) return result;
    writeCheckpoint();
    if (result.stop == StopReason::Interrupted) {
        result.message = fmt::format("interrupted at step {}; checkpoint written to {}. Run the same command with "
                                     "--resume to continue.",
                                     step, o.checkpoint.string());
        return result;
    }

    // With the parameter average, the last step's own held-out error first (float parameters),
    // so one run compares the two.
    std::vector<double> lastStepPsnr;
    if (average.started()) lastStepPsnr = errorsOnPairs(model, targets.validation, targets.validation.pairCount()).psnr();
    // Export, read the file back (half floats) and measure what was shipped.
    average.copyInto(parameters);
    Material material = model.toMaterial(o.name, dataset.baseRadius);
    material.description = o.description;
    saveMaterial(material, o.out, true);
    Material shipped = loadMaterial(o.out);
    NeuMipModel check(o.model, o.seed, o.initStddev);
    check.loadFrom(shipped);
    const nlohmann::json validation = validationOf(check, targets);
    result.finalPsnr = validation["psnr_db"].get<std::vector<double>>();
    result.trainingSeconds = trainingSeconds;

    nlohmann::json t;
    t["trainer"] = "neumip-train";
    t["source"] = dataset.source;
    t["dataset"] = o.dataset.string();
    t["dataset_name"] = dataset.name;
    t["command"] = o.commandLine;
    if (targets.hasQueries()) {
        int64_t queries = 0;
        for (int s = 0; s < L; ++s) queries += targets.queries.count(s);
        t["train_queries"] = queries;
    } else {
        t["train_pairs"] = targets.train.pairCount();
    }
    t["iterations"] = step;
    t["batch"] = o.batch;
    t["samples"] = step * int64_t(o.batch);
    t["optimizer"] = "adam";
    t["learning_rate"] = o.learningRate;
    t["final_learning_rate"] = o.finalLearningRate;
    t["learning_rate_decay_fraction"] = o.decayFraction;
    t["loss"] = lossName(o.loss);
    if (o.loss == Loss::Log && o.logKnee != 1.0) t["log_knee"] = o.logKnee;
    t["seed"] = o.seed;
    t["threads"] = o.threads;
    t["workers"] = o.workers;
    if (!workers.lostMessage().empty())
        t["workers_lost"] = {{"message", workers.lostMessage()}, {"at_step", workers.lostAtStep()}};
    t["init_stddev"] = o.initStddev;
    t["latent_learning_rate_scale"] = o.latentLearningRateScale;
    t["pyramid_curriculum"] = o.pyramidCurriculum;
    if (o.bakePyramidBlur) t["bake_pyramid_blur"] = true;
    t["level_decay"] = o.levelDecay;
    if (o.averageDecay > 0)
        t["parameter_average"] = {{"decay", o.averageDecay},
                                  {"from_step", average.fromStep()},
                                  {"last_step_psnr_db", lastStepPsnr},
                                  {"last_step_measure", "the validation PSNR of the last step's float parameters, "
                                                        "before the average replaced them"}};
    if (o.model.directionScale != 1.0) t["direction_scale"] = o.model.directionScale;
    t["networks"] = o.model.fusedMlp ? "fused" : "torch";
    if (!o.initFeatures.empty())
        t["init_features"] = {{"file", o.initFeatures.string()}, {"scale", o.initFeatureScale}};
    if (o.model.offset)
        t["curriculum"] = {{"offset_blur_start_texels", o.blurStart},
                           {"offset_blur_end_texels", o.blurEnd},
                           {"fraction_of_run", o.curriculumFraction},
                           {"offset_frozen_at_step", frozenAtStep}};
    t["training_seconds"] = std::round(trainingSeconds * 10) / 10;
    t["stopped"] = stopReasonName(result.stop);
    t["validation"] = validation;
    t["dataset_kind"] = targets.hasQueries() ? "queries" : "images";
    shipped.training = t;
    shipped.description = o.description;
    saveMaterial(shipped, o.out, true);
    return result;
}

ModelOptions modelOptionsOf(const Material& m) {
    ModelOptions o;
    o.resolution = m.pyramid.resolution;
    o.levels = m.pyramid.levelCount();
    o.channels = m.pyramid.channels;
    o.hidden = m.decoder.layers.front().outputs;
    o.layers = int(m.decoder.layers.size());
    o.decoderLayout = m.decoderLayout;
    o.offset = m.offset.has_value();
    if (m.offset) {
        o.offsetChannels = m.offset->texture.channels;
        o.offsetLevels = m.offset->texture.levelCount();
        o.offsetHidden = m.offset->network.layers.front().outputs;
        o.offsetLayers = int(m.offset->network.layers.size());
    }
    return o;  // min_cos, steps and the march: NeuMipModel::loadFrom takes them from the file
}

nlohmann::json evaluate(const std::filesystem::path& datasetFolder, const std::filesystem::path& materialFolder,
                        int threads) {
    setThreads(threads);
    const Dataset dataset = readDataset(datasetFolder);
    const Material material = loadMaterial(materialFolder);
    if (material.pyramid.resolution != dataset.resolution || std::abs(material.baseRadius - dataset.baseRadius) > 1e-6f)
        throw DatasetError(fmt::format("{}: resolution {} and sigma0 {} differ from the material's ({} and {})",
                                       (dataset.folder / "dataset.json").string(), dataset.resolution, dataset.baseRadius,
                                       material.pyramid.resolution, material.baseRadius));
    NeuMipModel model(modelOptionsOf(material));
    model.loadFrom(material);
    const DatasetTargets targets =
        buildTargets(dataset, material.pyramid.levelCount(), std::max(1, threads), circulantPeriodicBlur);
    return validationOf(model, targets);
}

}  // namespace neumip::train
