// Where the light read lands (docs/conventions.md, "The light read"): on the shadow ray of the
// visible point, the ray's midpoint inside the layer at scale 0.5.
#include <cmath>

#include <gtest/gtest.h>

#include "model/light_read.h"

namespace neumip {
namespace {

TEST(LightRead, LandsOnTheShadowRayOfTheVisiblePoint) {
    // A point 0.02 periods below the top (r = -0.02) lit from 30° elevation along +x: the shadow
    // ray rises 0.02 over 0.02 / tan 30° = 0.0346 periods towards +x; its midpoint is half that.
    const glm::vec3 wi(std::cos(0.5235988f), 0.0f, std::sin(0.5235988f));
    const glm::vec2 u = lightReadUv(0.5f, 0.2f, {0.3f, 0.4f}, -0.02f, wi);
    EXPECT_NEAR(u.x, 0.3f + 0.5f * 0.02f / std::tan(0.5235988f), 1e-6f);
    EXPECT_NEAR(u.y, 0.4f, 1e-7f);
    // Scale 1 is where the ray leaves the layer; no depth (no offset) reads at u' itself.
    EXPECT_NEAR(lightReadUv(1.0f, 0.2f, {0.3f, 0.4f}, -0.02f, wi).x, 0.3f + 0.02f / std::tan(0.5235988f), 1e-6f);
    EXPECT_EQ(lightReadUv(0.5f, 0.2f, {0.3f, 0.4f}, 0.0f, wi), glm::vec2(0.3f, 0.4f));
}

TEST(LightRead, ShiftIsBoundedAtGrazingLights) {
    // At ωi.z = 0.01 the shift would be 100 r; max(ωi.z, minCos) holds it at |r| / minCos.
    const glm::vec3 wi(std::sqrt(1.0f - 1e-4f), 0.0f, 0.01f);
    const glm::vec2 u = lightReadUv(1.0f, 0.25f, {0.0f, 0.0f}, -0.02f, wi);
    EXPECT_NEAR(u.x, 0.02f * wi.x / 0.25f, 1e-6f);
    EXPECT_TRUE(std::isfinite(u.x) && std::isfinite(u.y));
}

}  // namespace
}  // namespace neumip
