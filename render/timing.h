#pragma once
// Frame timing shared by neumip-bench, neumip-report and neumip-capture: medians, the process CPU
// clock and the interleaved loop. No GL here (library neumip_timing), so tools without a
// renderer (train/bench) can use it too.
#include <functional>
#include <vector>

namespace neumip {

// CPU time of the whole process, every thread (llvmpipe's rasteriser threads included), in ms:
// on a shared machine it moves far less with other load than wall-clock time does.
double processCpuMs();

// The median (mean of the middle two for an even count); NaN for no values.
double median(std::vector<double> values);

// One timed item's frames: wall-clock ms (as its draw returned them) and process CPU ms.
struct FrameSeries {
    std::vector<double> wall, cpu;
};

// `frames` rounds; in each round every draw runs once, in the order given, so machine noise hits
// them alike. A draw returns its own wall-clock ms (e.g. Renderer::draw: the draw with glFinish);
// the process CPU time around the call is recorded beside it. Warm-up is the caller's.
std::vector<FrameSeries> timeInterleaved(const std::vector<std::function<double()>>& draws, int frames);

}  // namespace neumip
