#include "viewer/gpu_timer.h"

namespace neumip::viewer {

GpuTimer::GpuTimer(const gl::Api& api, int queries) : pending_(size_t(queries), false) {
    for (int k = 0; k < queries; ++k) queries_.emplace_back(api);
}

void GpuTimer::begin() {
    if (queries_.empty()) return;
    if (pending_[next_]) {  // all queries in flight: drop the oldest result rather than wait
        pending_[next_] = false;
        oldest_ = (next_ + 1) % int(queries_.size());
    }
    queries_[next_].begin();
}

void GpuTimer::end() {
    if (queries_.empty()) return;
    queries_[next_].end();
    pending_[next_] = true;
    next_ = (next_ + 1) % int(queries_.size());
}

std::optional<double> GpuTimer::poll() {
    if (queries_.empty() || !pending_[oldest_] || !queries_[oldest_].ready()) return std::nullopt;
    pending_[oldest_] = false;
    const double ms = queries_[oldest_].milliseconds();
    oldest_ = (oldest_ + 1) % int(queries_.size());
    return ms;
}

}  // namespace neumip::viewer
