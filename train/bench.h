#pragma once
// `neumip-train --bench`: training samples/s of the model the options describe, on synthetic
// targets (no dataset needed), during the curriculum (offset blur on) and after it.
#include "train/options.h"

namespace neumip::train {
// keepMemory: keepFreedMemory() first (what train() does).
void runBenchmark(const TrainOptions& options, int steps, bool keepMemory = true);
}
