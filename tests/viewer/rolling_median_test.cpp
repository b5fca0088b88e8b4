#include <gtest/gtest.h>

#include "viewer/rolling_median.h"

using neumip::viewer::RollingMedian;

TEST(RollingMedian, MedianOfLastSamples) {
    RollingMedian m(3);
    EXPECT_EQ(m.median(), 0.0);
    m.add(5);
    m.add(1);
    EXPECT_EQ(m.median(), 3.0);  // even count: mean of the middle two
    m.add(100);                  // one outlier does not move it
    EXPECT_EQ(m.median(), 5.0);
    m.add(2);  // replaces the oldest (5): {2, 1, 100}
    m.add(3);  // replaces 1: {2, 3, 100}
    EXPECT_EQ(m.size(), 3u);
    EXPECT_EQ(m.median(), 3.0);
}
