#pragma once
// Every frame's time for the interaction benchmark (docs/viewer.md, "Interaction benchmark"): a
// CSV line per frame and, at the end, the median, 95th percentile and worst frame of each phase.
#include <filesystem>
#include <string>
#include <vector>

namespace neumip::viewer {

struct FrameRecord {
    int frame = 0;             // counted from the first frame of the script
    std::string phase;         // the script step's phase ("drag light", "material switch", ...)
    double ms = 0.0;           // wall clock from the previous swap to this one
    bool drew = false;         // the material was rendered this frame (else the last image was shown)
    bool reduced = false;      // rendered at the interactive scale
    bool compiled = false;     // this frame's draw compiled a program on the main thread
    bool pending = false;      // a background compile (or material load) was in flight
    int width = 0, height = 0; // the render size drawn (0 when nothing was drawn)
    double drawMs = 0.0;       // the draw alone, with a compile when there was one
    double compileMs = 0.0;    // of it: shader generation, compile and link (the JIT is in the draw)
};

struct PhaseStats {
    std::string phase;
    int frames = 0;
    double median = 0.0, p95 = 0.0, worst = 0.0;
};

// Median (the mean of the two middle values for an even count), 95th percentile (nearest rank:
// the ceil(0.95 n)-th smallest) and maximum of `ms`; all 0 for an empty list.
PhaseStats phaseStats(const std::string& phase, std::vector<double> ms);

// One PhaseStats per phase, in the order the phases first appear.
std::vector<PhaseStats> summarize(const std::vector<FrameRecord>& frames);

// The summary as a Markdown table, with the time to the first frame and the first full-size frame.
std::string formatSummary(const std::vector<PhaseStats>& phases, double firstFrameMs, double firstFullFrameMs);

// frame,phase,ms,drew,reduced,compiled,pending,width,height,draw_ms,compile_ms; throws std::runtime_error.
void writeFrameLog(const std::filesystem::path& file, const std::vector<FrameRecord>& frames);

}  // namespace neumip::viewer
