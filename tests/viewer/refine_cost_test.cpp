// How a full-size refine is cut into bands (viewer/refine_cost.h).
#include <gtest/gtest.h>

#include <string>

#include "viewer/refine_cost.h"

using neumip::viewer::RefineCost;

TEST(RefineCost, EstimatesFromTheSameProgramsLastDraw) {
    RefineCost<std::string> cost;
    cost.record("heavy", 50.0, 600, 360);  // 50 ms at a quarter of 1200 x 720: 200 ms full size
    cost.record("light", 25.0, 600, 360);  // drawn last, half the cost
    // Within a 120 ms budget: the heavy program needs 2 bands even though the light one drew last.
    EXPECT_EQ(cost.bandRows("heavy", 1200, 720, 120.0, 25.0 / (600 * 360)), 360);
    EXPECT_EQ(cost.bandRows("light", 1200, 720, 120.0, 25.0 / (600 * 360)), 720);
}

TEST(RefineCost, UnknownProgramTakesTheFallbackAndBandsAreBounded) {
    RefineCost<std::string> cost;
    EXPECT_EQ(cost.bandRows("new", 1200, 720, 120.0, 300.0 / (1200 * 720)), 240);  // 300 ms: 3 bands
    EXPECT_EQ(cost.bandRows("new", 1200, 720, 1e-3, 1.0), 90);                    // at most 8 bands
    cost.record("band", 30.0, 1200, 90);  // one band of 90 rows: 240 ms for the whole image
    EXPECT_EQ(cost.bandRows("band", 1200, 720, 120.0, 0.0), 360);
}
