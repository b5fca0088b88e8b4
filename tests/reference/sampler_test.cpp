// The low-discrepancy sampler: per pixel, the footprint points of a power-of-two spp form a
// (0, m, 2)-net, every dimension of a path is stratified, the sequence is deterministic per
// pixel key, and estimates are unbiased (the mean over pixels of a known integral converges to
// it, with a smaller error than the independent sampler).
#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "reference/sampler.h"

namespace neumip::reference {
namespace {

// The samples of one path: footprint (2D), then `bounces` BRDF samples (3 each).
std::vector<double> pathDimensions(PixelSampler& sampler, int bounces) {
    std::vector<double> out;
    const glm::dvec2 f = sampler.next2D();
    out.push_back(f.x);
    out.push_back(f.y);
    for (int b = 0; b < bounces; ++b) {
        float xi0, xi1, xi2;
        sampler.nextBrdf(xi0, xi1, xi2);
        out.push_back(xi1);
        out.push_back(xi2);
        out.push_back(xi0);
    }
    return out;
}

// points[k][d]: dimension d of sample k of one pixel.
std::vector<std::vector<double>> pixelSamples(SamplerKind kind, uint64_t key, int spp, int bounces) {
    PixelSampler sampler(kind, key);
    std::vector<std::vector<double>> points;
    for (int k = 0; k < spp; ++k) {
        sampler.startSample(uint32_t(k));
        points.push_back(pathDimensions(sampler, bounces));
    }
    return points;
}

// One point in every elementary interval [i/2^a, (i+1)/2^a) x [j/2^b, (j+1)/2^b), a + b = m.
bool isNet(const std::vector<std::vector<double>>& points, int dx, int dy) {
    const int n = int(points.size());
    const int m = int(std::lround(std::log2(n)));
    for (int a = 0; a <= m; ++a) {
        std::set<std::pair<int, int>> cells;
        for (const auto& p : points) cells.insert({int(p[dx] * (1 << a)), int(p[dy] * (1 << (m - a)))});
        if (int(cells.size()) != n) return false;
    }
    return true;
}

bool isStratified(const std::vector<std::vector<double>>& points, int d) {
    std::set<int> cells;
    for (const auto& p : points) {
        if (!(p[d] >= 0.0 && p[d] < 1.0)) return false;
        cells.insert(int(p[d] * points.size()));
    }
    return cells.size() == points.size();
}

TEST(Sampler, FootprintPointsOfOnePixelFormANet) {
    for (int spp : {1, 2, 4, 16, 64, 256})
        for (uint64_t key : {0ull, 1ull, 0x1234567ull, 0xfedcba9876543210ull}) {
            const auto points = pixelSamples(SamplerKind::Sobol, key, spp, 2);
            EXPECT_TRUE(isNet(points, 0, 1)) << "spp " << spp << " key " << key;
            // The second bounce's direction is a padded 2D group: a net too.
            EXPECT_TRUE(isNet(points, 5, 6)) << "spp " << spp << " key " << key;
            for (int d = 0; d < 8; ++d) EXPECT_TRUE(isStratified(points, d)) << "spp " << spp << " dimension " << d;
        }
}

TEST(Sampler, IndependentPointsAreNotANet) {
    // The test above can fail: independent points almost never fill every stratum.
    int nets = 0;
    for (uint64_t key = 0; key < 20; ++key) nets += isNet(pixelSamples(SamplerKind::Independent, key, 16, 1), 0, 1);
    EXPECT_LT(nets, 2);
}

TEST(Sampler, DeterministicPerPixelKey) {
    const auto a = pixelSamples(SamplerKind::Sobol, 77, 16, 2), b = pixelSamples(SamplerKind::Sobol, 77, 16, 2);
    const auto c = pixelSamples(SamplerKind::Sobol, 78, 16, 2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    // Drawing the samples in another order gives the same points.
    PixelSampler sampler(SamplerKind::Sobol, 77);
    for (int k = 15; k >= 0; --k) {
        sampler.startSample(uint32_t(k));
        EXPECT_EQ(pathDimensions(sampler, 2), a[k]);
    }
}

TEST(Sampler, SobolDimensionsMatchTheReferenceConstruction) {
    // Dimensions 0 and 1 of the table are van der Corput and the (x + 1) dimension.
    for (uint32_t i = 0; i < 1000; ++i) {
        EXPECT_EQ(sobol::dimension(0, i), sobol::dimension0(i));
        EXPECT_EQ(sobol::dimension(1, i), sobol::dimension1(i));
    }
    // Unscrambled Sobol points of dimensions 2 and 3 (Joe-Kuo), the first 8 in natural order
    // (the published Gray-code order lists them as 0.5 0.25 0.75 0.625 0.125 0.875 0.375 and
    // 0.5 0.25 0.75 0.875 0.375 0.625 0.125).
    const double d2[] = {0.0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
    const double d3[] = {0.0, 0.5, 0.75, 0.25, 0.125, 0.625, 0.875, 0.375};
    for (uint32_t i = 0; i < 8; ++i) {
        EXPECT_EQ(sobol::toDouble(sobol::dimension(2, i)), d2[i]) << i;
        EXPECT_EQ(sobol::toDouble(sobol::dimension(3, i)), d3[i]) << i;
    }
}

TEST(Sampler, EstimatesAreUnbiasedAndBetterThanIndependent) {
    // f over the 5 dimensions of a one-bounce path with a known integral: a smooth term and a
    // discontinuous one (a disc in the footprint square, like an edge in the mesostructure).
    auto f = [](const std::vector<double>& x) {
        const double disc = (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.4) * (x[1] - 0.4) < 0.09 ? 1.0 : 0.0;
        return disc + x[2] * x[3] + 0.5 * std::cos(2.0 * M_PI * x[4]) * x[0];
    };
    const double exact = M_PI * 0.09 + 0.25;
    constexpr int kPixels = 4000, kSpp = 16;
    double squaredError[2] = {0.0, 0.0}, mean[2] = {0.0, 0.0};
    for (int kind = 0; kind < 2; ++kind)
        for (int p = 0; p < kPixels; ++p) {
            const auto points = pixelSamples(kind == 0 ? SamplerKind::Independent : SamplerKind::Sobol, hashKey(5, uint64_t(p)), kSpp, 1);
            double estimate = 0.0;
            for (const auto& x : points) estimate += f(x) / kSpp;
            mean[kind] += estimate / kPixels;
            squaredError[kind] += (estimate - exact) * (estimate - exact) / kPixels;
        }
    for (int kind = 0; kind < 2; ++kind) {
        // 4 standard errors of the mean over pixels.
        EXPECT_NEAR(mean[kind], exact, 4.0 * std::sqrt(squaredError[kind] / kPixels)) << kind;
    }
    EXPECT_LT(squaredError[1], 0.5 * squaredError[0]);
}

}  // namespace
}  // namespace neumip::reference
