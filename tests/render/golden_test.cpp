// Golden images: every shot of tests/goldens/*.json rendered by OSMesa, tone-mapped and quantised
// as neumip-capture writes PNGs, against the committed PNG. A failing shot writes the new image
// and a diff image next to the test binary. Regenerate with scripts/update-goldens.sh.
#include <cmath>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "imaging/tonemap.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;

// Tolerance. llvmpipe output is deterministic for one Mesa/LLVM build: it was bit-identical
// across runs, across LP_NUM_THREADS 1 and 2, and between OSMesa and EGL (scripts/check-determinism.sh).
// Another CPU may make LLVM pick other instructions (FMA or not), changing the last bits of a
// float, which can flip the 8-bit rounding of a value that sits on a boundary: at most one code
// value, on few pixels. So: no channel may differ by more than 1 code value, and at most 0.5 % of
// channels may differ at all. A real change (a sign, a level, a weight) moves whole regions by
// many code values and fails both bounds.
constexpr int kMaxCodeDifference = 1;
constexpr double kMaxDifferingFraction = 0.005;

int code(float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesCommittedImages) {
    const fs::path sceneFile = fs::path(NEUMIP_SOURCE_DIR) / "tests/goldens" / GetParam();
    const std::vector<Shot> shots = loadScene(sceneFile);
    Renderer renderer(testing::osmesaContext());
    std::map<std::string, Material> materials;
    const fs::path failures = fs::current_path() / "golden-failures";
    for (const Shot& shot : shots) {
        SCOPED_TRACE(shot.name);
        auto it = materials.find(shot.material.string());
        if (it == materials.end()) it = materials.emplace(shot.material.string(), loadMaterial(shot.material)).first;
        if (renderer.material() != &it->second) renderer.setMaterial(it->second);
        renderer.draw(shot, {.specialise = true, .foldSceneConstants = true});  // as neumip-capture does
        const Image rendered = toneMap(renderer.readback(), shot.exposure);
        ASSERT_TRUE(fs::exists(shot.output)) << shot.output << " is missing: run scripts/update-goldens.sh";
        const Image golden = readImage(shot.output);
        ASSERT_EQ(golden.width, rendered.width);
        ASSERT_EQ(golden.height, rendered.height);
        int worst = 0;
        size_t differing = 0;
        Image diff(rendered.width, rendered.height, 3);
        Image actual(rendered.width, rendered.height, 3);
        for (int y = 0; y < rendered.height; ++y)
            for (int x = 0; x < rendered.width; ++x)
                for (int c = 0; c < 3; ++c) {
                    const int d = std::abs(code(rendered.at(x, y, c)) - code(golden.at(x, y, c)));
                    worst = std::max(worst, d);
                    differing += d != 0;
                    diff.at(x, y, c) = std::min(1.0f, d * 16.0f / 255.0f);  // ×16 so 1-code differences show
                    actual.at(x, y, c) = rendered.at(x, y, c);
                }
        const double fraction = double(differing) / double(rendered.width * rendered.height * 3);
        const bool ok = worst <= kMaxCodeDifference && fraction <= kMaxDifferingFraction;
        if (!ok) {
            writeImage(failures / (shot.name + ".png"), actual);
            writeImage(failures / (shot.name + ".diff.png"), diff);
        }
        EXPECT_TRUE(ok) << "worst difference " << worst << " code values, " << 100.0 * fraction
                        << " % of channels differ; new image and diff (x16) in " << failures;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::Values("goldens.json", "shipped.json"),
                         [](const auto& info) { return fs::path(info.param).stem().string(); });

}  // namespace
}  // namespace neumip
