#include "reference/progress.h"

#include <cstdio>
#include <unistd.h>

namespace neumip::reference {

std::string formatDuration(double seconds) {
    const long s = long(seconds + 0.5);
    char buffer[32];
    if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
    return buffer;
}

Progress::Progress(std::string label, uint64_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), terminal_(isatty(2)),
      start_(std::chrono::steady_clock::now()), lastDraw_(start_) {}

Progress::~Progress() { finish(); }

double Progress::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(uint64_t work, uint64_t rays) {
    done_ += work;
    rays_ += rays;
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double interval = terminal_ ? 0.5 : 10.0;
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || std::chrono::duration<double>(now - lastDraw_).count() < interval) return;
    lastDraw_ = now;
    draw(false);
}

void Progress::finish() {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    if (enabled_) draw(true);
}

void Progress::draw(bool final) {
    const double elapsed = seconds();
    const uint64_t done = done_.load();
    const double fraction = total_ ? double(done) / double(total_) : 1.0;
    constexpr int kWidth = 30;
    const int filled = int(fraction * kWidth);
    std::string bar(filled, '#');
    bar.resize(kWidth, '.');
    const double rate = elapsed > 0.0 ? double(rays_.load()) / elapsed : 0.0;
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "%s%s [%s] %5.1f%%  %.2f Mrays/s  elapsed %s  ETA %s%s", terminal_ ? "\r" : "",
                 label_.c_str(), bar.c_str(), 100.0 * fraction, rate * 1e-6, formatDuration(elapsed).c_str(),
                 final ? "0:00" : formatDuration(eta).c_str(), (final || !terminal_) ? "\n" : "");
    std::fflush(stderr);
}

}  // namespace neumip::reference
