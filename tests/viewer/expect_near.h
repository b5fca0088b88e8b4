#pragma once
// Tolerance and vector comparison shared by the viewer's math tests.
#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace neumip::viewer::testing {

// Single-precision arithmetic and trigonometry on numbers of order 1: a few ulps.
inline constexpr float kEps = 1e-5f;

inline void expectNear(glm::vec3 a, glm::vec3 b, float eps = kEps) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

}  // namespace neumip::viewer::testing
