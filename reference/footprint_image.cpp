#include "reference/footprint_image.h"

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

namespace neumip::reference {

glm::vec2 gaussianPair(const glm::dvec2& xi) {
    const double u1 = 1.0 - xi.x;  // (0, 1]: log stays finite
    const double u2 = xi.y;
    const double r = std::sqrt(-2.0 * std::log(u1));
    return {float(r * std::cos(2.0 * M_PI * u2)), float(r * std::sin(2.0 * M_PI * u2))};
}

void forEachRow(int rows, int threads, const std::function<void(int, RayCounter&)>& row,
                const std::function<void(uint64_t)>& rowDone) {
    std::atomic<int> nextRow{0};
    auto work = [&]() {
        for (int r; (r = nextRow++) < rows;) {
            RayCounter counter;
            row(r, counter);
            if (rowDone) rowDone(counter.rays);
        }
    };
    const int count = std::max(1, std::min(threads, rows));
    std::vector<std::thread> pool;
    for (int t = 1; t < count; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
}

glm::dvec3 estimateFootprint(const PeriodicScene& scene, const MaterialSource& source, const glm::dvec2& u,
                             double sigmaPeriods, const glm::vec3& wo, const PatchLight& light, int spp, int bounces,
                             SamplerKind kind, uint64_t pixelKey, RayCounter& counter) {
    PixelSampler sampler(kind, pixelKey);
    glm::dvec3 sum(0.0);
    for (int k = 0; k < spp; ++k) {
        sampler.startSample(uint32_t(k));
        const glm::vec2 g = gaussianPair(sampler.next2D());
        const glm::vec3 origin(float(u.x + sigmaPeriods * g.x), float(u.y + sigmaPeriods * g.y), 0.0f);
        sum += glm::dvec3(tracePath(scene, source, origin, -wo, light, bounces, sampler, counter));
    }
    return sum / double(spp);
}

Image renderFootprintImage(const PeriodicScene& scene, const MaterialSource& source, const glm::vec3& wi,
                           const glm::vec3& wo, const FootprintSettings& s, const std::function<void(uint64_t)>& rowDone) {
    const int n = s.resolution;
    Image image(n, n, 3);
    if (wi.z <= 0.0f || wo.z <= 0.0f) return image;  // the surface faces away: M = 0
    const PatchLight light = PatchLight::directional(wi);
    forEachRow(
        n, s.threads,
        [&](int r, RayCounter& counter) {
            for (int i = 0; i < n; ++i) {
                const glm::dvec2 u(s.shift.x + (i + 0.5) / n, s.shift.y + 1.0 - (r + 0.5) / n);
                const glm::dvec3 m = estimateFootprint(scene, source, u, s.sigma / n, wo, light, s.spp, s.bounces, s.sampler,
                                                       hashKey(s.key, uint64_t(i), uint64_t(r)), counter);
                for (int c = 0; c < 3; ++c) image.at(i, r, c) = float(m[c]);
            }
        },
        rowDone);
    return image;
}

}  // namespace neumip::reference
