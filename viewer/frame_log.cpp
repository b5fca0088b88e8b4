#include "viewer/frame_log.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace neumip::viewer {

PhaseStats phaseStats(const std::string& phase, std::vector<double> ms) {
    PhaseStats s;
    s.phase = phase;
    s.frames = int(ms.size());
    if (ms.empty()) return s;
    std::sort(ms.begin(), ms.end());
    const size_t n = ms.size();
    s.median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    const size_t rank = size_t(std::ceil(0.95 * double(n)));
    s.p95 = ms[std::max<size_t>(rank, 1) - 1];
    s.worst = ms.back();
    return s;
}

std::vector<PhaseStats> summarize(const std::vector<FrameRecord>& frames) {
    std::vector<std::string> order;
    for (const FrameRecord& f : frames)
        if (std::find(order.begin(), order.end(), f.phase) == order.end()) order.push_back(f.phase);
    std::vector<PhaseStats> out;
    for (const std::string& phase : order) {
        std::vector<double> ms;
        for (const FrameRecord& f : frames)
            if (f.phase == phase) ms.push_back(f.ms);
        out.push_back(phaseStats(phase, std::move(ms)));
    }
    return out;
}

std::string formatSummary(const std::vector<PhaseStats>& phases, double firstFrameMs, double firstFullFrameMs) {
    std::string s = "| phase | frames | median ms | p95 ms | worst ms |\n|---|---|---|---|---|\n";
    for (const PhaseStats& p : phases)
        s += fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.1f} |\n", p.phase, p.frames, p.median, p.p95, p.worst);
    s += fmt::format("first frame {:.0f} ms after launch, first full-size frame {:.0f} ms\n", firstFrameMs, firstFullFrameMs);
    return s;
}

void writeFrameLog(const std::filesystem::path& file, const std::vector<FrameRecord>& frames) {
    std::ofstream out(file);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write the frame log", file.string()));
    out << "frame,phase,ms,drew,reduced,compiled,pending,width,height,draw_ms,compile_ms\n";
    for (const FrameRecord& f : frames)
        out << fmt::format("{},{},{:.2f},{},{},{},{},{},{},{:.2f},{:.2f}\n", f.frame, f.phase, f.ms, int(f.drew), int(f.reduced),
                           int(f.compiled), int(f.pending), f.width, f.height, f.drawMs, f.compileMs);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write the frame log", file.string()));
}

}  // namespace neumip::viewer
