// Hard shadows of a box ridge have the length trigonometry predicts, on the side away from the
// light, in the right place of the image (which also checks the image's orientation).
#include <cmath>

#include <gtest/gtest.h>

#include "reference/footprint_image.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

struct ShadowMeasure {
    double length;    // periods
    double centroid;  // periods, along the light's horizontal direction
};

// A ridge occupying [0.5, 0.75) along one axis (x when alongU, else y), infinite along the
// other, of height H over a floor at z = -H; lit from angle θ toward +axis, seen from above.
ShadowMeasure measureShadow(bool alongU, double thetaDeg) {
    constexpr int kHeightTexels = 256, kPixels = 128;
    constexpr float kDepth = 0.2f;
    const auto dir = testing::temporaryFolder(alongU ? "shadow_u" : "shadow_v");
    const auto height = testing::writeHeightImage(dir / "h.exr", kHeightTexels, [&](float u, float v) {
        const float t = alongU ? u : v;
        return (t >= 0.5f && t < 0.75f) ? 1.0f : 0.0f;
    });
    const MaterialSource source = testing::whiteLambertHeightfield(height, kDepth);
    const PeriodicScene scene(source, 2);
    const double theta = thetaDeg * M_PI / 180.0;
    const glm::vec3 wi = alongU ? glm::vec3(std::sin(theta), 0.0, std::cos(theta)) : glm::vec3(0.0, std::sin(theta), std::cos(theta));
    FootprintSettings s;
    s.resolution = kPixels;
    s.spp = 32;
    s.bounces = 0;  // shadows are black: only the direct light
    s.threads = 2;
    const Image image = renderFootprintImage(scene, source, wi, glm::vec3(0, 0, 1), s);
    // Darkness 1 - M / cosθi integrated over the floor and the ridge's top, t in [0, 0.625):
    // everything lit there (floor, top) has M = cosθi, so this is the dark extent seen from
    // above: the floor's shadow plus the ridge's wall facing away from the light.
    double length = 0.0, moment = 0.0;
    int lines = 0;
    for (int line = 0; line < kPixels; ++line, ++lines)
        for (int k = 0; k < kPixels; ++k) {
            const double t = (k + 0.5) / kPixels;
            if (t >= 0.625) continue;
            // alongU: pixel column k; else v = t is row kPixels - 1 - k (top row first, v up)
            const float m = alongU ? image.at(k, line, 0) : image.at(line, kPixels - 1 - k, 0);
            const double dark = (1.0 - m / wi.z) / kPixels;
            length += dark;
            moment += dark * t;
        }
    return {length / lines, moment / length};
}

void expectShadow(bool alongU, double thetaDeg) {
    constexpr double kDepth = 0.2, kHeightTexel = 1.0 / 256;
    const ShadowMeasure m = measureShadow(alongU, thetaDeg);
    const double expected = kDepth * std::tan(thetaDeg * M_PI / 180.0);
    // The wall is a ramp from the last floor texel centre to the first top texel centre; its top
    // edge, which casts the shadow, is at 0.5 + half a height texel. The dark extent seen from
    // above runs from that edge back toward the light's opposite side by H tanθ.
    const double edge = 0.5 + 0.5 * kHeightTexel;
    // Tolerance 1e-3 periods (1/8 pixel): Monte Carlo noise of the 4 edge pixels per line, averaged
    // over 128 lines, is 4σ < 4e-4; sampling the Gaussian-filtered step at pixel centres differs
    // from its integral by < 1e-4 (Poisson summation, σ = half a pixel).
    EXPECT_NEAR(m.length, expected, 1e-3) << (alongU ? "u" : "v") << " θ " << thetaDeg;
    EXPECT_NEAR(m.centroid, edge - 0.5 * expected, 1e-3) << (alongU ? "u" : "v") << " θ " << thetaDeg;
}

TEST(Shadow, RidgeAlongUAt30And60Degrees) {
    expectShadow(true, 30.0);
    expectShadow(true, 60.0);
}

TEST(Shadow, RidgeAlongVAt30And60Degrees) {
    expectShadow(false, 30.0);
    expectShadow(false, 60.0);
}

}  // namespace
}  // namespace neumip::reference
