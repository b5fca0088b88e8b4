#include "render/timing.h"

#include <algorithm>
#include <cmath>
#include <ctime>

namespace neumip {

double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<FrameSeries> timeInterleaved(const std::vector<std::function<double()>>& draws, int frames) {
    std::vector<FrameSeries> series(draws.size());
    for (int k = 0; k < frames; ++k)
        for (size_t d = 0; d < draws.size(); ++d) {
            const double cpu0 = processCpuMs();
            series[d].wall.push_back(draws[d]());
            series[d].cpu.push_back(processCpuMs() - cpu0);
        }
    return series;
}

}  // namespace neumip
