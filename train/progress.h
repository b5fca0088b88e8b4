#pragma once
// The one-line progress display of a training run.
#include <chrono>
#include <cstdint>
#include <string>

namespace neumip::train {

struct ProgressState {
    int64_t step = 0, iterations = 0;
    double loss = 0;
    double validationPsnr = 0;  // mean over levels of the watched held-out subset
    double level0Psnr = 0;
    double samplesPerSecond = 0;
    double elapsedSeconds = 0;
    double etaSeconds = 0;
    double fraction = -1;  // of the run (steps or time budget); < 0: step / iterations
};

std::string formatDuration(double seconds);
std::string formatProgress(const ProgressState& state, int barWidth = 24);

// Redraws in place on a terminal (at most every 0.25 s); writes a plain line every `lineSeconds`
// otherwise (logs of background runs).
class ProgressPrinter {
public:
    explicit ProgressPrinter(bool quiet, double lineSeconds = 20.0);
    void update(const ProgressState& state, bool force = false);
    void finish();

private:
    bool quiet_, terminal_;
    double lineSeconds_;
    std::chrono::steady_clock::time_point last_{};
    bool drawn_ = false;
};

}  // namespace neumip::train
