#include "train/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <unistd.h>

namespace neumip::train {

std::string formatDuration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--:--";
    const int64_t s = int64_t(std::llround(seconds));
    if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
    return fmt::format("{}:{:02}", s / 60, s % 60);
}

std::string formatProgress(const ProgressState& p, int barWidth) {
    const double fraction = p.fraction >= 0 ? std::min(p.fraction, 1.0)
                            : p.iterations > 0 ? std::clamp(double(p.step) / double(p.iterations), 0.0, 1.0) : 0.0;
    const int filled = int(std::lround(fraction * barWidth));
    return fmt::format("[{}{}] {:3.0f}% {}/{} loss {:.5f} val {:.2f} dB (L0 {:.2f}) {:.0f}k samples/s {} ETA {}",
                       std::string(filled, '#'), std::string(barWidth - filled, '.'), 100 * fraction, p.step,
                       p.iterations, p.loss, p.validationPsnr, p.level0Psnr, p.samplesPerSecond / 1000,
                       formatDuration(p.elapsedSeconds), formatDuration(p.etaSeconds));
}

ProgressPrinter::ProgressPrinter(bool quiet, double lineSeconds)
    : quiet_(quiet), terminal_(isatty(fileno(stderr))), lineSeconds_(lineSeconds) {}

void ProgressPrinter::update(const ProgressState& state, bool force) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && since < (terminal_ ? 0.25 : lineSeconds_)) return;
    last_ = now;
    if (terminal_) {
        std::fprintf(stderr, "\r%s\033[K", formatProgress(state).c_str());
        drawn_ = true;
    } else {
        std::fprintf(stderr, "%s\n", formatProgress(state).c_str());
    }
    std::fflush(stderr);
}

void ProgressPrinter::finish() {
    if (drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
}

}  // namespace neumip::train
