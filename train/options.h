#pragma once
// Everything a training run is configured by: model sizes, the optimisation and the run's files.
// The defaults are the shipped configuration (docs/training.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "material/layout.h"

namespace neumip::train {

// L1; MSE + 0.1 L1; or the log-space loss of the NeuMIP authors: MSE of log1p(max(y, -0.1))
// against log1p(t), plus 0.01 L1 on the linear values (HDR highlights stop dominating); or
// relmse, the same weighting without log space's bias on noisy targets: MSE of
// (y - t) / (1 + sg(y)), plus 0.01 L1.
// The log loss takes a knee K: the MSE of K log1p(max(y, -0.1) / K) against K log1p(t / K). Values
// well below K are compared almost linearly, values above it logarithmically; K = 1 is the
// authors' loss, and a larger K weighs a bright highlight's error closer to how linear PSNR does.
enum class Loss { L1, MseL1, Log, RelMse };
const char* lossName(Loss loss);

struct ModelOptions {
    int resolution = 256;    // R: level-0 texels per period (must equal the dataset's)
    int levels = 8;          // L pyramid levels
    int channels = 7;        // c latent channels
    bool offset = true;      // false: the baseline neural MBTF without the offset module
    int offsetChannels = 7;  // c_off
    int offsetLevels = 8;    // L_off (clamped to L)
    int hidden = 20;         // width of the decoder's hidden layers (docs/training.md, "Network width")
    int layers = 4;          // linear layers per network (ReLU between them)
    // Width of the offset network's hidden layers; 0: `hidden`. The shipped materials use 16
    // (docs/training.md, "Offset network width"), passed by the scripts: left at 0 here, since
    // at 16 the trainer's 400-step smoke run on the synthetic dataset stalled (13 dB, 33 at 20).
    int offsetHidden = 0;
    int offsetWidth() const { return offsetHidden > 0 ? offsetHidden : hidden; }
    int offsetLayers = 0;    // linear layers of the offset network; 0: `layers`
    int offsetDepth() const { return offsetLayers > 0 ? offsetLayers : layers; }
    float minCos = 0.6f;     // the 0.6 of H (NEUMIP.md §4)
    int offsetSteps = 1;     // fixed-point steps of the offset (material.json offset.steps)
    // > 0: the offset marches the view ray in this many depth steps down to marchDepth
    // (material.json offset.march) instead of taking fixed-point steps.
    int marchSamples = 0;
    double marchDepth = 0.1;
    // The decoder sees its direction inputs (x, y of each, in [-1, 1]) multiplied by this while
    // training; the export folds it into the first layer's weights, so files and shaders do not
    // change. Adam moves every weight by about the learning rate per step, so a scale s lets the
    // first layer reach s times steeper functions of the directions (a narrow highlight lobe, a
    // shadow edge at a grazing light) as fast as the latents' features.
    double directionScale = 1.0;
    DecoderLayout decoderLayout;  // the decoder's direction inputs and whether cos θi is factored out
    // The networks run as one hand-written operation (train/fused_mlp.h); false: torch's Linear and
    // ReLU modules, the same function in another summation order (the bench's comparison).
    bool fusedMlp = true;
};

struct TrainOptions {
    std::filesystem::path dataset;
    std::filesystem::path out;          // NAME.neumip folder
    std::string name;                   // material name; default: the dataset's
    std::string description;
    ModelOptions model;
    std::optional<int> requiredResolution;   // --resolution given: must equal the dataset's
    std::optional<float> requiredBaseRadius; // --base-radius given: must equal the dataset's
    int64_t iterations = 6000;
    int batch = 1 << 14;
    double learningRate = 3e-3;
    double finalLearningRate = 3e-4;  // exponential decay over the last `decayFraction` of the run
    double decayFraction = 0.3;
    Loss loss = Loss::L1;
    double logKnee = 1.0;             // K of the log loss (above)
    uint64_t seed = 1;
    int threads = 1;
    // Processes training data-parallel, each on its share of every batch, with `threads` each
    // (WorkerGroup). The result is that of one process up to float rounding.
    int workers = 1;
    // Curriculum (NEUMIP paper): the offset texture is seen through a periodic Gaussian blur whose
    // σ (level-0 texels) decays exponentially from blurStart to blurEnd over the first
    // curriculumFraction of the run; then the blur is baked in and the offset texture frozen.
    double blurStart = 8.0;
    double blurEnd = 1.0;
    double curriculumFraction = 1.0 / 3.0;
    // The latents' learning rate is this times the networks' (both follow the same schedule).
    double latentLearningRateScale = 1.0;
    // Also blur the pyramid during the curriculum (σ as the offset's, / 2^s per level), then not.
    bool pyramidCurriculum = false;
    // Where the curriculum ends, bake its last pyramid blur into the levels (as T_off's is) instead
    // of dropping it, so the decoder does not see the levels turn sharp from one step to the next.
    bool bakePyramidBlur = false;
    // Level sampling: P(level s) proportional to 2^(-levelDecay s); 0: uniform over the levels.
    double levelDecay = 0.0;
    // Exponential moving average of the parameters from the end of the curriculum on, exported
    // instead of the last step's values (ParameterAverage); 0: off.
    double averageDecay = 0.0;
    double initStddev = 0.1;          // pyramid latents ~ N(0, initStddev²); offset texture zeros
    // Optional MIP-mapped EXR of per-texel mesostructure features (neumip-reference features):
    // the latents start from them instead of noise (NeuMipModel::startFromFeatures).
    std::filesystem::path initFeatures;
    double initFeatureScale = 1.0;    // the standard deviation each feature channel starts with
    double maxMinutes = 0;            // > 0: stop (and export) when training time reaches this
    double validateEverySeconds = 15;
    double checkpointEverySeconds = 60;
    int validationSamplesPerLevel = 8192;  // the fixed held-out subset watched during training
    std::filesystem::path checkpoint;  // default: OUT.ckpt beside the output folder
    std::filesystem::path log;         // CSV; default: OUT.csv beside the output folder
    bool resume = false;
    bool quiet = false;                // no progress bar (tests)
    std::string commandLine;           // recorded in the provenance
    // Test hooks: act as if Ctrl-C came after this step / as if the loss were NaN at this step.
    int64_t interruptAtStep = -1;
    int64_t nonFiniteAtStep = -1;
    int64_t loseWorkerAtStep = -1;  // the workers other than rank 0 exit at this step
};

}  // namespace neumip::train
