// The benchmark's per-phase statistics (viewer/frame_log.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "viewer/frame_log.h"

using namespace neumip::viewer;

TEST(PhaseStats, OddCount) {
    const PhaseStats s = phaseStats("drag", {30, 10, 50, 20, 40});
    EXPECT_EQ(s.phase, "drag");
    EXPECT_EQ(s.frames, 5);
    EXPECT_DOUBLE_EQ(s.median, 30.0);
    EXPECT_DOUBLE_EQ(s.p95, 50.0);  // ceil(0.95 * 5) = 5th smallest
    EXPECT_DOUBLE_EQ(s.worst, 50.0);
}

TEST(PhaseStats, EvenCountAndNearestRankPercentile) {
    std::vector<double> ms;
    for (int k = 1; k <= 40; ++k) ms.push_back(41 - k);  // 40 .. 1, unsorted
    const PhaseStats s = phaseStats("orbit", ms);
    EXPECT_EQ(s.frames, 40);
    EXPECT_DOUBLE_EQ(s.median, 20.5);
    EXPECT_DOUBLE_EQ(s.p95, 38.0);  // ceil(0.95 * 40) = 38th smallest
    EXPECT_DOUBLE_EQ(s.worst, 40.0);
}

TEST(PhaseStats, OneAndNone) {
    const PhaseStats one = phaseStats("x", {7});
    EXPECT_DOUBLE_EQ(one.median, 7.0);
    EXPECT_DOUBLE_EQ(one.p95, 7.0);
    EXPECT_DOUBLE_EQ(one.worst, 7.0);
    const PhaseStats none = phaseStats("y", {});
    EXPECT_EQ(none.frames, 0);
    EXPECT_EQ(none.worst, 0.0);
}

TEST(PhaseStats, SummarizeKeepsTheOrderOfFirstAppearance) {
    std::vector<FrameRecord> frames;
    for (auto [phase, ms] : std::vector<std::pair<const char*, double>>{{"drag", 10}, {"idle", 1}, {"drag", 30}, {"switch", 5}}) {
        FrameRecord r;
        r.phase = phase;
        r.ms = ms;
        frames.push_back(r);
    }
    const std::vector<PhaseStats> s = summarize(frames);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].phase, "drag");
    EXPECT_EQ(s[0].frames, 2);
    EXPECT_DOUBLE_EQ(s[0].median, 20.0);
    EXPECT_EQ(s[1].phase, "idle");
    EXPECT_EQ(s[2].phase, "switch");
    const std::string table = formatSummary(s, 1234.4, 1500.0);
    EXPECT_NE(table.find("| drag | 2 | 20.0 | 30.0 | 30.0 |"), std::string::npos) << table;
    EXPECT_NE(table.find("first frame 1234 ms"), std::string::npos) << table;
}

TEST(FrameLog, WritesOneCsvLinePerFrame) {
    const auto file = std::filesystem::temp_directory_path() / ("neumip_frame_log_" + std::to_string(::getpid()) + ".csv");
    FrameRecord r;
    r.phase = "drag light";
    r.ms = 12.345;
    r.drew = r.reduced = true;
    r.width = 600;
    r.height = 360;
    writeFrameLog(file, {r, r});
    std::ifstream in(file);
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header, "frame,phase,ms,drew,reduced,compiled,pending,width,height,draw_ms,compile_ms");
    std::getline(in, line);
    EXPECT_EQ(line, "0,drag light,12.35,1,1,0,0,600,360,0.00,0.00");
    std::filesystem::remove(file);
}
