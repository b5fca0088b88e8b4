// neumip-train: fits a NeuMIP material to a reference dataset (docs/training.md).
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "material/material.h"
#include "train/bench.h"
#include "train/shell_quote.h"
#include "train/trainer.h"

int main(int argc, char** argv) {
    using namespace neumip::train;
    TrainOptions o;
    CLI::App app{"Trains a NeuMIP neural material (latent pyramid, neural offset, decoder) on a dataset written "
                 "by `neumip-reference dataset`, and writes it as a NAME.neumip folder."};
    std::string dataset, out, loss = "l1";
    bool noOffset = false, bench = false, benchPlainMalloc = false, torchMlp = false;
    int benchSteps = 10;
    std::optional<int> resolution;
    std::optional<float> baseRadius;
    app.add_option("dataset", dataset, "dataset folder (dataset.json + images/)");
    app.add_option("--out,-o", out, "output material folder, e.g. materials/wool.neumip");
    app.add_option("--name", o.name, "material name (default: the dataset's)");
    app.add_option("--description", o.description, "material description");
    app.add_option("--resolution", resolution, "expected dataset resolution R (checked)");
    app.add_option("--base-radius", baseRadius, "expected dataset sigma0 in texels (checked)");
    app.add_option("--levels", o.model.levels, "pyramid levels L")->capture_default_str()->check(CLI::Range(1, 16));
    app.add_option("--channels", o.model.channels, "latent channels c")->capture_default_str()->check(CLI::Range(1, 64));
    app.add_flag("--no-offset", noOffset, "no neural offset module (the baseline neural MBTF)");
    app.add_flag("--torch-mlp", torchMlp,
                 "run the networks as torch's Linear and ReLU modules instead of the fused operation (same function, slower)");
    app.add_option("--offset-channels", o.model.offsetChannels, "offset texture channels")
        ->capture_default_str()->check(CLI::Range(1, 64));
    app.add_option("--offset-levels", o.model.offsetLevels, "offset texture levels (clamped to L)")
        ->capture_default_str()->check(CLI::Range(1, 16));
    app.add_option("--hidden", o.model.hidden, "hidden layer width of the decoder (and of the offset network with --offset-hidden 0)")
        ->capture_default_str()->check(CLI::Range(1, 1024));
    app.add_option("--offset-hidden", o.model.offsetHidden, "hidden layer width of the offset network (0: --hidden; the shipped materials: 16)")
        ->capture_default_str()->check(CLI::Range(0, 1024));
    app.add_option("--level-decay", o.levelDecay, "level sampling: P(level s) ~ 2^(-decay s); 0 uniform, 2 by texel count")
        ->capture_default_str()->check(CLI::Range(0.0, 8.0));
    app.add_option("--layers", o.model.layers, "linear layers per network (of the decoder with --offset-layers)")
        ->capture_default_str()->check(CLI::Range(1, 16));
    app.add_option("--offset-layers", o.model.offsetLayers, "linear layers of the offset network (0: --layers)")
        ->capture_default_str()->check(CLI::Range(0, 16));
    app.add_option("--offset-steps", o.model.offsetSteps,
                   "fixed-point steps of the offset: the depth read again where the previous step landed (1: the paper's)")
        ->capture_default_str()->check(CLI::Range(1, neumip::kMaxOffsetSteps));
    std::vector<double> march;
    app.add_option("--march", march,
                   "N DEPTH: the offset marches the view ray in N depth steps down to DEPTH (periods) and takes its first "
                   "hit of the network's surface depth DEPTH sigmoid(F_off), instead of fixed-point steps")
        ->expected(2);
    app.add_option("--iterations", o.iterations, "training steps")->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--batch", o.batch, "queries per step")->capture_default_str()->check(CLI::Range(1, 1 << 22));
    app.add_option("--lr", o.learningRate, "Adam learning rate")->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--final-lr", o.finalLearningRate, "learning rate at the last step")
        ->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--decay-fraction", o.decayFraction, "last fraction of the run with exponential lr decay")
        ->capture_default_str()->check(CLI::Range(0.0, 1.0));
    app.add_option("--loss", loss, "l1, mse+l1 (MSE + 0.1 L1), log (MSE of log1p values + 0.01 L1) or relmse (MSE of (y - t) / (1 + y), "
                   "the scale held fixed, + 0.01 L1)")
        ->capture_default_str()->check(CLI::IsMember({"l1", "mse+l1", "log", "relmse"}));
    app.add_option("--log-knee", o.logKnee,
                   "K of the log loss: MSE of K log1p(y / K) against K log1p(t / K) (1: the authors'; larger: highlights weigh more)")
        ->capture_default_str()->check(CLI::Range(0.01, 1000.0));
    std::vector<std::string> decoderInputs{"wi", "wo"};
    app.add_option("--decoder-inputs", decoderInputs, "direction inputs of the decoder, in order (wi wo half)")
        ->capture_default_str()->check(CLI::IsMember({"wi", "wo", "half"}));
    app.add_option("--min-cos", o.model.minCos,
                   "min_cos of the offset's H: the uv shift is r (wo.x, wo.y) / max(wo.z, min_cos) (0.6: the paper's)")
        ->capture_default_str()->check(CLI::Range(0.05, 1.0));
    app.add_option("--direction-scale", o.model.directionScale,
                   "the decoder's direction inputs are multiplied by this while training (folded into the exported weights)")
        ->capture_default_str()->check(CLI::Range(0.01, 100.0));
    app.add_option("--latent-lr-scale", o.latentLearningRateScale, "latent textures' learning rate / the networks'")
        ->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--init-features", o.initFeatures,
                   "start the latents from this MIP-mapped EXR of mesostructure features (neumip-reference features)");
    app.add_option("--init-feature-scale", o.initFeatureScale, "standard deviation of each started feature channel")
        ->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--average-decay", o.averageDecay,
                   "export an exponential moving average of the parameters (decay per step, e.g. 0.999) from the end of the curriculum on; 0: the last step's")
        ->capture_default_str()->check(CLI::Range(0.0, 0.99999));
    app.add_flag("--pyramid-curriculum", o.pyramidCurriculum,
                 "blur the pyramid levels too during the curriculum (sigma / 2^level)");
    app.add_flag("--bake-pyramid-blur", o.bakePyramidBlur,
                 "with --pyramid-curriculum: where the curriculum ends, bake its last blur into the levels instead of dropping it");
    std::vector<float> lightReadScales;
    float lightReadMinCos = neumip::LightRead{}.minCos;
    app.add_option("--light-read", lightReadScales,
                   "the decoder also reads the pyramid on the light's shadow ray, at each of these multiples of the offset "
                   "depth along -wi from the offset lookup (0.5: the ray's midpoint in the layer; needs the offset module; "
                   "0: off)")
        ->expected(1, neumip::layout::kMaxLightReads);
    app.add_option("--light-read-min-cos", lightReadMinCos, "the light read's shift uses max(cos theta_i, this)")
        ->capture_default_str()->check(CLI::Range(1e-3, 1.0));
    app.add_flag("--cosine-factored", o.model.decoderLayout.cosineFactored,
                 "the decoder predicts M / cos(theta_i); cos(theta_i) is multiplied back");
    app.add_option("--seed", o.seed, "seed of the initialisation and of the query stream")->capture_default_str();
    app.add_option("--threads", o.threads, "threads (torch and OpenBLAS)")->capture_default_str()->check(CLI::Range(1, 64));
    app.add_option("--workers", o.workers,
                   "processes training data-parallel, each on its share of every batch with --threads threads (2 on a two-core machine)")
        ->capture_default_str()->check(CLI::Range(1, 16));
    app.add_option("--blur-start", o.blurStart, "curriculum: offset texture blur sigma at step 0 (texels)")
        ->capture_default_str();
    app.add_option("--blur-end", o.blurEnd, "curriculum: blur sigma when the offset texture is frozen")
        ->capture_default_str();
    app.add_option("--curriculum-fraction", o.curriculumFraction, "fraction of the run before the freeze")
        ->capture_default_str()->check(CLI::Range(0.0, 1.0));
    app.add_option("--max-minutes", o.maxMinutes, "stop and export after this much training time (0: no limit)")
        ->capture_default_str();
    app.add_option("--validate-every", o.validateEverySeconds, "seconds between validations (CSV rows)")
        ->capture_default_str();
    app.add_option("--checkpoint-every", o.checkpointEverySeconds, "seconds between checkpoints")->capture_default_str();
    app.add_option("--checkpoint", o.checkpoint, "checkpoint file (default: OUT.ckpt)");
    app.add_option("--log", o.log, "CSV log (default: OUT.csv)");
    app.add_flag("--resume", o.resume, "continue from the checkpoint");
    app.add_flag("--quiet", o.quiet, "no progress output");
    app.add_flag("--bench", bench, "print training samples/s on synthetic data and exit");
    app.add_option("--bench-steps", benchSteps, "timed steps per benchmark phase")->capture_default_str();
    app.add_flag("--bench-plain-malloc", benchPlainMalloc, "benchmark without keeping freed memory in the heap");
    std::string evaluateFolder;
    bool writeValidation = false;
    app.add_option("--evaluate", evaluateFolder,
                   "measure this material folder against DATASET (held-out pairs, training samples, held-out queries), "
                   "print the table and exit; trains nothing");
    app.add_flag("--write-validation", writeValidation,
                 "with --evaluate: replace the material.json's training.validation with the measurement");
    CLI11_PARSE(app, argc, argv);
    if (!evaluateFolder.empty()) {
        if (dataset.empty()) {
            std::fprintf(stderr, "neumip-train: --evaluate needs the DATASET to measure against\n");
            return 2;
        }
        try {
            const nlohmann::json v = evaluate(dataset, evaluateFolder, o.threads);
            const auto pairs = v["psnr_db"].get<std::vector<double>>(), train = v["train_psnr_db"].get<std::vector<double>>();
            const bool hasQueries = v.contains("held_out_queries");
            std::printf("%s against %s (PSNR dB, linear)\nlevel  held-out pairs  training samples  %s\n", evaluateFolder.c_str(),
                        dataset.c_str(), hasQueries ? "held-out queries  train - held-out queries" : "");
            for (size_t s = 0; s < pairs.size(); ++s) {
                std::printf("%5zu  %14.2f  %16.2f", s, pairs[s], train[s]);
                if (hasQueries) {
                    const double q = v["held_out_queries"]["psnr_db"][s].get<double>();
                    std::printf("  %16.2f  %+26.2f", q, train[s] - q);
                }
                std::printf("\n");
            }
            if (writeValidation) {
                // Only this block changes: the textures and the rest of the file stay byte for byte.
                const std::filesystem::path file = std::filesystem::path(evaluateFolder) / "material.json";
                nlohmann::json doc = nlohmann::json::parse(std::ifstream(file));
                doc["training"]["validation"] = v;
                const std::filesystem::path partial = file.string() + ".partial";
                std::ofstream(partial) << doc.dump(1) << "\n";
                std::filesystem::rename(partial, file);
                std::printf("wrote %s: training.validation\n", file.c_str());
            }
            return 0;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "neumip-train: %s\n", e.what());
            return 1;
        }
    }

    o.model.offset = !noOffset;
    o.model.fusedMlp = !torchMlp;
    o.loss = loss == "l1" ? Loss::L1 : loss == "log" ? Loss::Log : loss == "relmse" ? Loss::RelMse : Loss::MseL1;
    if (o.logKnee != 1.0 && o.loss != Loss::Log) {
        std::fprintf(stderr, "neumip-train: --log-knee shapes the log loss only (give --loss log)\n");
        return 2;
    }
    o.model.decoderLayout.directions.clear();
    for (const std::string& name : decoderInputs) {
        neumip::DirectionInput d;
        neumip::layout::parseDirectionInput(name, d);
        o.model.decoderLayout.directions.push_back(d);
    }
    if (lightReadScales == std::vector<float>{0.0f}) lightReadScales.clear();
    if (!lightReadScales.empty()) {
        if (noOffset) {
            std::fprintf(stderr, "neumip-train: --light-read follows the offset network's depth (drop --no-offset)\n");
            return 2;
        }
        for (float scale : lightReadScales)
            if (!(std::isfinite(scale) && scale != 0.0f)) {
                std::fprintf(stderr, "neumip-train: --light-read: each scale must be a finite non-zero number (got %g)\n", scale);
                return 2;
            }
        o.model.decoderLayout.lightRead = neumip::LightRead{lightReadScales, lightReadMinCos};
    }
    if (!march.empty()) {
        const double samples = march[0], depth = march[1];
        if (noOffset || o.model.offsetSteps != 1) {
            std::fprintf(stderr, "neumip-train: --march replaces the offset's fixed-point steps (needs the offset and --offset-steps 1)\n");
            return 2;
        }
        if (!(samples >= 1 && samples <= neumip::kMaxMarchSamples && samples == std::floor(samples)) || !(depth > 0 && depth <= 1)) {
            std::fprintf(stderr, "neumip-train: --march N DEPTH: N must be an integer in 1..%d and DEPTH in (0, 1] (got %g %g)\n",
                         neumip::kMaxMarchSamples, samples, depth);
            return 2;
        }
        o.model.marchSamples = int(samples);
        o.model.marchDepth = depth;
    }
    o.requiredResolution = resolution;
    o.requiredBaseRadius = baseRadius;
    for (int k = 0; k < argc; ++k) {
        const std::string arg = argv[k];
        o.commandLine += (k ? " " : "") + neumip::train::shellQuoted(arg);
    }
    try {
        if (bench) {
            if (resolution) o.model.resolution = *resolution;
            runBenchmark(o, benchSteps, !benchPlainMalloc);
            return 0;
        }
        if (dataset.empty() || out.empty()) {
            std::fprintf(stderr, "neumip-train: DATASET and --out are required (see --help)\n");
            return 2;
        }
        o.dataset = dataset;
        o.out = out;
        const TrainResult r = train(o);
        if (r.stop == StopReason::NonFinite) {
            std::fprintf(stderr, "neumip-train: %s\n", r.message.c_str());
            return 3;
        }
        if (r.stop == StopReason::Interrupted) {
            std::fprintf(stderr, "neumip-train: %s\n", r.message.c_str());
            return 130;
        }
        std::string levels;
        for (size_t s = 0; s < r.finalPsnr.size(); ++s) levels += fmt::format(" L{} {:.2f}", s, r.finalPsnr[s]);
        std::printf("%s: %s after %lld steps, %.1f s of training; validation PSNR (dB):%s\n", out.c_str(),
                    stopReasonName(r.stop), (long long)r.steps, r.trainingSeconds, levels.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neumip-train: %s\n", e.what());
        return 1;
    }
}
