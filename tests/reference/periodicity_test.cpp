// The patch is infinite and periodic: a dataset image covers exactly one period (shifting the
// window by half a period rolls the image by half its size, so its edges continue each other),
// and grazing rays that leave the tile meet the neighbouring tiles, not a hole.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "reference/footprint_image.h"
#include "reference/source.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

MaterialSource texturedHeightfield(const std::filesystem::path& dir, float depth) {
    const auto height = testing::writeHeightImage(dir / "h.exr", 64, [](float u, float v) {
        return 0.5f + 0.3f * std::sin(2 * kPi * (2 * u + v)) * std::cos(2 * kPi * 3 * v) + 0.15f * std::sin(2 * kPi * 5 * u);
    });
    Image albedo(64, 64, 3);
    for (int r = 0; r < 64; ++r)
        for (int i = 0; i < 64; ++i) {
            albedo.at(i, r, 0) = 0.2f + 0.6f * float(i) / 63;  // a ramp: not periodic itself, only wrapped
            albedo.at(i, r, 1) = 0.8f - 0.6f * float(r) / 63;
            albedo.at(i, r, 2) = 0.5f;
        }
    writeImage(dir / "albedo.exr", albedo);
    const nlohmann::json object = {{"kind", "heightfield"}, {"height", "h.exr"}, {"height_scale", depth},
                                   {"albedo", "albedo.exr"}, {"brdf", {{"specular", 0.3}, {"roughness", 0.3}}}};
    return parseSource(object, dir, "test");
}

// With σ = 0 and direct light only, every pixel is one deterministic ray through its centre,
// so two windows that see the same points give the same numbers up to float rounding.
FootprintSettings deterministic(int resolution) {
    FootprintSettings s;
    s.resolution = resolution;
    s.sigma = 0.0;
    s.spp = 1;
    s.bounces = 0;
    return s;
}

// Mean over pixels of |a(i, r) - b((i + di) mod R, (r + dr) mod R)|.
double meanRolledDifference(const Image& a, const Image& b, int di, int dr) {
    const int n = a.width;
    double sum = 0.0;
    for (int r = 0; r < n; ++r)
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) sum += std::abs(a.at(i, r, c) - b.at((i + di) % n, (r + dr) % n, c));
    return sum / (3.0 * n * n);
}

double meanValue(const Image& a) {
    double sum = 0.0;
    for (float x : a.pixels) sum += x;
    return sum / a.pixels.size();
}

TEST(Periodicity, HalfPeriodShiftRollsTheImage) {
    const MaterialSource source = texturedHeightfield(testing::temporaryFolder("roll"), 0.2f);
    const PeriodicScene scene(source, 1);
    const glm::vec3 wi = glm::normalize(glm::vec3(0.4f, -0.3f, 0.8f)), wo = glm::normalize(glm::vec3(-0.5f, 0.4f, 0.7f));
    constexpr int n = 32;
    FootprintSettings s = deterministic(n);
    const Image base = renderFootprintImage(scene, source, wi, wo, s);
    s.shift = {0.5, 0.25};  // u + 1/2: column i shows column i + 16; v + 1/4: row r shows row r - 8
    const Image shifted = renderFootprintImage(scene, source, wi, wo, s);
    const double difference = meanRolledDifference(shifted, base, n / 2, n - n / 4);
    // Only float rounding of coordinates near 0.5 differs; a ray that grazes an edge can flip to
    // the other triangle, so allow a mean of 1e-4 of the mean value (one such flip in 1000 pixels).
    EXPECT_LT(difference, 1e-4 * meanValue(base));
    // Control: the same comparison without the roll is far off, so the test can fail.
    EXPECT_GT(meanRolledDifference(shifted, base, 0, 0), 100 * 1e-4 * meanValue(base));
}

TEST(Periodicity, WholePeriodShiftChangesNothing) {
    const MaterialSource source = texturedHeightfield(testing::temporaryFolder("whole"), 0.2f);
    const PeriodicScene scene(source, 1);
    const glm::vec3 wi = glm::normalize(glm::vec3(-0.6f, 0.2f, 0.6f)), wo = glm::normalize(glm::vec3(0.7f, 0.5f, 0.4f));
    FootprintSettings s = deterministic(32);
    const Image base = renderFootprintImage(scene, source, wi, wo, s);
    s.shift = {-3.0, 2.0};
    const Image far = renderFootprintImage(scene, source, wi, wo, s);
    EXPECT_LT(meanRolledDifference(far, base, 0, 0), 1e-4 * meanValue(base));  // as above
}

TEST(Periodicity, GrazingViewSeesTheNeighbouringPeriod) {
    // H = 0.5 and |ωo.xy| = 0.95: primary rays travel up to 0.5 · 0.95 / 0.31 = 1.5 periods
    // sideways, so most pixels see a neighbouring tile.
    const MaterialSource source = texturedHeightfield(testing::temporaryFolder("grazing"), 0.5f);
    const PeriodicScene scene(source, 1);
    const float z = std::sqrt(1.0f - 0.95f * 0.95f);
    // A ray from near the period's +x edge heading +x hits beyond it.
    SurfaceHit hit;
    ASSERT_TRUE(scene.intersect({0.95f, 0.5f, 0.0f}, {0.95f, 0.0f, -z}, 1e30f, hit));
    EXPECT_GT(hit.position.x, 1.0f);
    // Lit from straight above, nothing on a heightfield is in shadow and every facet faces up,
    // so every pixel that meets the surface is > 0: a hole in the patch would be black.
    FootprintSettings s;
    s.resolution = 32;
    s.spp = 2;
    s.bounces = 0;
    for (float azimuth : {0.3f, 2.0f, 4.0f}) {
        const glm::vec3 wo(0.95f * std::cos(azimuth), 0.95f * std::sin(azimuth), z);
        const Image image = renderFootprintImage(scene, source, {0, 0, 1}, wo, s);
        for (int r = 0; r < s.resolution; ++r)
            for (int i = 0; i < s.resolution; ++i) EXPECT_GT(image.at(i, r, 1), 0.0f) << i << ", " << r << " azimuth " << azimuth;
    }
}

// Rays parallel to a cell edge at ±δ from it (the worst case: each stays in its own cell all
// the way) see the same surface, for every shipped source.
int jumpsAcross(const PeriodicScene& scene, const MaterialSource& source, bool edgeAlongV, float edge, int rays) {
    constexpr float kDelta = 1e-6f;  // 16 float ulps at 1: far below any feature
    const PatchLight light = PatchLight::directional(glm::normalize(glm::vec3(0.5f, -0.4f, 0.8f)));
    Random random(11);
    int jumps = 0;
    for (int k = 0; k < rays; ++k) {
        const float along = random.uniform(), phi = 2.0f * kPi * random.uniform(), r = 0.95f * std::sqrt(random.uniform());
        // Direction in the plane of the edge: no component across it.
        const glm::vec3 d = edgeAlongV ? glm::vec3(0.0f, r * std::cos(phi), -std::sqrt(1.0f - r * r * std::cos(phi) * std::cos(phi)))
                                       : glm::vec3(r * std::cos(phi), 0.0f, -std::sqrt(1.0f - r * r * std::cos(phi) * std::cos(phi)));
        float m[2];
        for (int side = 0; side < 2; ++side) {
            const float across = edge + (side == 0 ? -kDelta : kDelta);
            const glm::vec3 origin = edgeAlongV ? glm::vec3(across, along, 0.0f) : glm::vec3(along, across, 0.0f);
            PixelSampler unused(SamplerKind::Independent, 0);
            RayCounter counter;
            m[side] = tracePath(scene, source, origin, glm::normalize(d), light, 0, unused, counter).y;
        }
        if (std::abs(m[0] - m[1]) > 1e-3f) ++jumps;
    }
    return jumps;
}

TEST(Periodicity, ShippedSourcesAreContinuousAcrossCellEdges) {
    for (const char* name : {"cliff", "specular", "wool", "wool_twisted"}) {
        const MaterialSource source = loadSource(std::filesystem::path(NEUMIP_SOURCE_DIR) / "sources" / (std::string(name) + ".json"));
        const PeriodicScene scene(source, 2);
        constexpr int kRays = 500;
        for (bool alongV : {true, false}) {
            // The same statistic on an interior line counts the genuine silhouette and shadow
            // edges that fall between the two rays; the cell edge must not add to it beyond
            // 2 in 500 (both counts are expected below 1: δ is tiny).
            const int interior = jumpsAcross(scene, source, alongV, 0.5f, kRays);
            const int edge = jumpsAcross(scene, source, alongV, 1.0f, kRays);
            EXPECT_LE(edge, interior + 2) << name << (alongV ? " edge along v" : " edge along u");
        }
    }
}

}  // namespace
}  // namespace neumip::reference
