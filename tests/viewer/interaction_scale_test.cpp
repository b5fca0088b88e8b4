// When the viewer renders at the interactive scale (viewer/interaction_scale.h).
#include <gtest/gtest.h>

#include "viewer/interaction_scale.h"

using namespace neumip::viewer;

TEST(InteractionScale, ReducedWhileInputIsActive) {
    const InteractionScale o{0.5f, 0.2};
    EXPECT_EQ(interactionFactor(o, true, 0.0), 0.5f);
    EXPECT_EQ(interactionFactor(o, true, -1.0), 0.5f);  // the first input ever
}

TEST(InteractionScale, StaysReducedUntilTheInputSettles) {
    const InteractionScale o{0.5f, 0.2};
    EXPECT_EQ(interactionFactor(o, false, 0.05), 0.5f);
    EXPECT_EQ(interactionFactor(o, false, 0.199), 0.5f);
    EXPECT_EQ(interactionFactor(o, false, 0.2), 1.0f);
    EXPECT_EQ(interactionFactor(o, false, 3.0), 1.0f);
}

TEST(InteractionScale, FullSizeWithoutAnyInput) {
    EXPECT_EQ(interactionFactor(InteractionScale{0.5f, 0.2}, false, -1.0), 1.0f);
}

TEST(InteractionScale, ScaleOneTurnsItOff) {
    const InteractionScale off{1.0f, 0.2};
    EXPECT_EQ(interactionFactor(off, true, 0.0), 1.0f);
    EXPECT_EQ(interactionFactor(off, false, 0.1), 1.0f);
    EXPECT_EQ(secondsUntilRefine(off, 0.1), 0.0);
}

TEST(InteractionScale, SecondsUntilRefine) {
    const InteractionScale o{1.0f / 3.0f, 0.25};
    EXPECT_DOUBLE_EQ(secondsUntilRefine(o, 0.05), 0.2);
    EXPECT_EQ(secondsUntilRefine(o, 0.3), 0.0);
    EXPECT_EQ(secondsUntilRefine(o, -1.0), 0.0);
}
