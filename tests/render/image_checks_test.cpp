// The content check of image comparisons (image_checks.h) must refuse what it is there to refuse.
#include <cmath>

#include <gtest/gtest.h>

#include "image_checks.h"

namespace neumip {
namespace {

TEST(ImageChecks, RefusesBlackFlatAndNonFiniteImages) {
    EXPECT_FALSE(testing::showsContent(Image()));
    EXPECT_FALSE(testing::showsContent(Image(8, 8, 4, 0.0f))) << "black";
    EXPECT_FALSE(testing::showsContent(Image(8, 8, 4, 0.3f))) << "one colour";
    Image alphaOnly(8, 8, 4, 0.0f);
    alphaOnly.at(3, 3, 3) = 1.0f;
    EXPECT_FALSE(testing::showsContent(alphaOnly)) << "only coverage differs";
    Image nan(8, 8, 3, 0.2f);
    nan.at(1, 1, 0) = std::nanf("");
    nan.at(2, 1, 1) = INFINITY;
    EXPECT_FALSE(testing::showsContent(nan)) << "flat apart from non-finite values";
    Image lit(8, 8, 3, 0.0f);
    lit.at(5, 2, 1) = 0.5f;
    EXPECT_TRUE(testing::showsContent(lit));
}

}  // namespace
}  // namespace neumip
