// neumip-view --input-script under Xvfb: drag frames are drawn at the interactive scale and refined
// once the input stops; a toggle's program compiles on the worker while the old image stays, and
// its first draw on the main thread is reduced; the frame log and the summary come out.
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "material/test_material.h"
#include "xvfb_run.h"

namespace fs = std::filesystem;
using namespace neumip;
using neumip::test::haveXvfb, neumip::test::readText, neumip::test::run, neumip::test::underXvfb;

namespace {


struct Row {
    std::string phase;
    bool drew, reduced, compiled, pending;
    int width;
};

std::vector<Row> readLog(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);  // header
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream s(line);
        for (std::string v; std::getline(s, v, ',');) f.push_back(v);
        if (f.size() < 9) continue;
        rows.push_back({f[1], f[3] == "1", f[4] == "1", f[5] == "1", f[6] == "1", std::stoi(f[7])});
    }
    return rows;
}

class ViewerInteraction : public ::testing::Test {
protected:
    void SetUp() override {
        if (!haveXvfb()) GTEST_SKIP() << "xvfb-run / Xvfb not installed (Debian package xvfb)";
        dir = fs::temp_directory_path() / ("neumip_viewer_interaction_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        saveMaterial(makeTestMaterial(TestMaterialOptions{}), dir / "test.neumip");
    }
    void TearDown() override {
        if (!HasFailure() && !dir.empty()) fs::remove_all(dir);
    }
    std::string view(const std::string& args) const {
        return underXvfb(NEUMIP_VIEW_EXE " " + (dir / "test.neumip").string() +
               " --width 320 --height 200 --no-vsync --interactive-scale 0.5 " + args);
    }
    fs::path dir;
};

}  // namespace

TEST_F(ViewerInteraction, ScriptReducesRefinesAndCompilesInTheBackground) {
    std::ofstream(dir / "script.json") << R"({"steps": [
        {"action": "drag_light", "from": [0.3, 0.4], "to": [0.7, 0.6], "frames": 4},
        {"action": "wait_idle"},
        {"action": "toggle", "option": "shadow"}]})";
    const fs::path log = dir / "out.txt", csv = dir / "frames.csv";
    ASSERT_EQ(run(view("--input-script " + (dir / "script.json").string() + " --frame-log " + csv.string()), log), 0)
        << readText(log);
    const std::string out = readText(log);
    EXPECT_NE(out.find("| phase | frames | median ms | p95 ms | worst ms |"), std::string::npos) << out;
    EXPECT_NE(out.find("| drag light | 4 |"), std::string::npos) << out;
    const std::vector<Row> rows = readLog(csv);
    ASSERT_FALSE(rows.empty());
    int drags = 0, refines = 0, toggleReducedCompiles = 0, toggleCompiles = 0;
    for (const Row& r : rows) {
        if (r.phase == "drag light" && r.drew) {
            EXPECT_TRUE(r.reduced);
            EXPECT_EQ(r.width, 160);
            ++drags;
        }
        if (r.phase == "idle refine" && r.drew && !r.reduced && r.width == 320) ++refines;
        if (r.phase == "toggle" && r.compiled) {
            ++toggleCompiles;
            toggleReducedCompiles += r.reduced;
        }
    }
    EXPECT_GE(drags, 1);
    EXPECT_EQ(refines, 1);
    // The shadow toggle's program came from the worker: one main-thread compile (from the disk
    // cache), drawn reduced, then refined at full size as the step's last frame.
    EXPECT_EQ(toggleCompiles, 1);
    EXPECT_EQ(toggleReducedCompiles, 1);
    EXPECT_EQ(rows.back().phase, "toggle");
    EXPECT_TRUE(rows.back().drew && !rows.back().reduced);
    EXPECT_EQ(rows.back().width, 320);
}

TEST_F(ViewerInteraction, SlowRefineIsDrawnInBands) {
    // A band budget no draw fits: the refine after the drag takes the most bands (8), one per
    // frame at full size; only the last shows the whole image (the others keep it "reduced").
    std::ofstream(dir / "script.json") << R"({"steps": [
        {"action": "drag_light", "from": [0.3, 0.4], "to": [0.7, 0.6], "frames": 3},
        {"action": "wait_idle"}]})";
    const fs::path log = dir / "out.txt", csv = dir / "frames.csv";
    ASSERT_EQ(run(view("--refine-band-ms 0.001 --input-script " + (dir / "script.json").string() + " --frame-log " + csv.string()), log), 0)
        << readText(log);
    std::vector<Row> bands;
    for (const Row& r : readLog(csv))
        if (r.phase == "idle refine" && r.drew && r.width == 320) bands.push_back(r);
    ASSERT_EQ(bands.size(), 8u);
    for (size_t k = 0; k + 1 < bands.size(); ++k) EXPECT_TRUE(bands[k].reduced) << "band " << k;
    EXPECT_FALSE(bands.back().reduced);
}

TEST_F(ViewerInteraction, BadScriptIsRefusedWithOneLine) {
    std::ofstream(dir / "bad.json") << R"({"steps": [{"action": "zoom", "frames": 3}]})";
    const fs::path log = dir / "out.txt";
    EXPECT_EQ(run(view("--input-script " + (dir / "bad.json").string()), log), 1);
    EXPECT_NE(readText(log).find("neumip-view: " + (dir / "bad.json").string() + ": field \"steps[0].steps\": missing"),
              std::string::npos)
        << readText(log);
}
