#pragma once
// One training run: dataset -> fitted NeuMIP material (docs/training.md).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "material/material.h"

#include "train/options.h"

namespace neumip::train {

enum class StopReason { Completed, TimeLimit, Interrupted, NonFinite };
const char* stopReasonName(StopReason reason);

struct TrainResult {
    StopReason stop = StopReason::Completed;
    int64_t steps = 0;
    double trainingSeconds = 0;
    std::vector<double> initialPsnr;  // watched held-out subset, per level, before the first step
    std::vector<double> finalPsnr;    // all held-out pixels, per level, of the exported material
    std::string message;              // what to tell the user when the run did not complete
};

// Runs the whole thing: reads and checks the dataset, trains, validates, writes options.out (and
// the checkpoint and CSV log as it goes). Throws DatasetError / std::runtime_error on bad input.
TrainResult train(const TrainOptions& options);

// The curriculum's blur σ (texels, on level 0) at fraction f of the run: --blur-start decaying
// exponentially to --blur-end at --curriculum-fraction, then held; 0 when it never blurs
// (--blur-start 0 or --curriculum-fraction 0). T_off is frozen with its value at the end.
double blurSigmaAt(const TrainOptions& o, double f);

// The architecture of a material file's networks and textures, as model options.
ModelOptions modelOptionsOf(const Material& material);

// Measures a material file against a dataset as a training run's export does: the
// training.validation block of material.json (held-out pairs, training samples, held-out queries).
nlohmann::json evaluate(const std::filesystem::path& dataset, const std::filesystem::path& material, int threads);

// Ask a running train() to checkpoint and return (what Ctrl-C does).
void requestStop();

}  // namespace neumip::train
