// The offset march (docs/conventions.md, "The offset march"): the view ray's first passage below
// the surface depth s = D sigmoid(F_off), refined by the secant of the bracketing samples.
#include <cmath>

#include <gtest/gtest.h>

#include "material/test_material.h"
#include "model/guards.h"
#include "model/offset.h"

namespace neumip {
namespace {

// An offset module whose network ignores its inputs: s = D sigmoid(b) everywhere, a flat surface.
OffsetModule flatSurface(float bias, int samples, float depth) {
    OffsetModule off = *makeTestMaterial({.resolution = 16, .levels = 3, .marchSamples = samples, .marchDepth = depth}).offset;
    DenseLayer& last = off.network.layers.back();
    for (float& w : last.weight) w = 0.0f;
    last.bias[0] = bias;
    return off;
}

TEST(OffsetMarch, HitsAFlatSurfaceExactlyAwayFromTheViewer) {
    // s = 0.1 sigmoid(0.4) = 0.0599 lies between samples 4 and 5 of 8 (0.05, 0.0625); the secant of
    // a flat surface is exact. The hit lies along -ωo.xy: a view from +x sees points further -x.
    const float depth = 0.1f, s = depth / (1.0f + std::exp(-0.4f));
    const OffsetModule off = flatSurface(0.4f, 8, depth);
    const glm::vec3 wo = glm::normalize(glm::vec3(0.8f, -0.3f, 0.5f));
    float r = 0.0f;
    const glm::vec2 u = offsetUv(off, {0.3f, 0.6f}, 0.0f, wo, &r);
    const glm::vec2 d = glm::vec2(wo.x, wo.y) / offsetCosine(wo.z, off.minCos);
    EXPECT_NEAR(r, -s, 1e-6f);
    EXPECT_NEAR(u.x, 0.3f - s * d.x, 1e-6f);
    EXPECT_NEAR(u.y, 0.6f - s * d.y, 1e-6f);
    EXPECT_LT(u.x, 0.3f);
    EXPECT_GT(u.y, 0.6f);
    // Seen along the normal the ray does not move, whatever the depth.
    EXPECT_EQ(offsetUv(off, {0.3f, 0.6f}, 0.0f, {0.0f, 0.0f, 1.0f}), glm::vec2(0.3f, 0.6f));
}

TEST(OffsetMarch, TakesTheFirstPassageBelowTheSurface) {
    // One sample: the only bracket is [0, D]; the secant of a flat surface still lands on it.
    const float depth = 0.2f, s = depth / (1.0f + std::exp(1.5f));
    float r = 0.0f;
    offsetUv(flatSurface(-1.5f, 1, depth), {0.0f, 0.0f}, 0.0f, glm::normalize(glm::vec3(0.5f, 0.5f, 0.3f)), &r);
    EXPECT_NEAR(r, -s, 1e-6f);
    // A varying surface: wherever the march stops, the ray there is at (or within rounding of)
    // the surface, and every earlier sample was above it.
    const OffsetModule off = *makeTestMaterial({.resolution = 32, .levels = 3, .marchSamples = 16, .marchDepth = 0.3f}).offset;
    const glm::vec3 wo = glm::normalize(glm::vec3(-0.7f, 0.2f, 0.2f));
    const glm::vec2 d = glm::vec2(wo.x, wo.y) / offsetCosine(wo.z, off.minCos);
    int deep = 0;
    for (int k = 0; k < 64; ++k) {
        const glm::vec2 u0(0.017f * k, 0.031f * k);
        float depthR = 0.0f;
        offsetUv(off, u0, 0.0f, wo, &depthR);
        const float t = -depthR;
        ASSERT_GT(t, 0.0f);
        ASSERT_LE(t, 0.3f);
        deep += t > 0.1f;
        auto surface = [&](float ray) { return 0.3f / (1.0f + std::exp(-offsetDepth(off, u0 - ray * d, 0.0f, wo))); };
        const int j = int(std::ceil(t / (0.3f / 16) - 1e-4f));  // the sample that ended the march
        for (int i = 0; i < j; ++i) EXPECT_GT(surface(i * 0.3f / 16), i * 0.3f / 16) << "sample " << i << " of query " << k;
        EXPECT_NEAR(surface(t), t, 0.3f / 16) << "query " << k;
    }
    EXPECT_GT(deep, 0) << "the test surface must send some rays past the first samples";
}

}  // namespace
}  // namespace neumip
