#include "reference/footprint_image.h"

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

namespace neumip::reference {

glm::vec2 gaussianPair(Random& random) {
    const double u1 = 1.0 - random.uniformDouble();  // (0, 1]: log stays finite
    const double u2 = random.uniformDouble();
    const double r = std::sqrt(-2.0 * std::log(u1));
    return {float(r * std::cos(2.0 * M_PI * u2)), float(r * std::sin(2.0 * M_PI * u2))};
}

Image renderFootprintImage(const PeriodicScene& scene, const MaterialSource& source, const glm::vec3& wi,
                           const glm::vec3& wo, const FootprintSettings& s, const std::function<void(uint64_t)>& rowDone) {
    const int n = s.resolution;
    Image image(n, n, 3);
    if (wi.z <= 0.0f || wo.z <= 0.0f) return image;  // the surface faces away: M = 0
    const PatchLight light = PatchLight::directional(wi);
    std::atomic<int> nextRow{0};
    auto work = [&]() {
        for (int r; (r = nextRow++) < n;) {
            RayCounter counter;
            for (int i = 0; i < n; ++i) {
                Random random(hashKey(s.key, uint64_t(i), uint64_t(r)));
                const double u = s.shift.x + (i + 0.5) / n, v = s.shift.y + 1.0 - (r + 0.5) / n;
                glm::dvec3 sum(0.0);
                for (int k = 0; k < s.spp; ++k) {
                    const glm::vec2 g = gaussianPair(random);
                    const glm::vec3 origin(float(u + s.sigma / n * g.x), float(v + s.sigma / n * g.y), 0.0f);
                    sum += glm::dvec3(tracePath(scene, source, origin, -wo, light, s.bounces, random, counter));
                }
                for (int c = 0; c < 3; ++c) image.at(i, r, c) = float(sum[c] / s.spp);
            }
            if (rowDone) rowDone(counter.rays);
        }
    };
    const int threads = std::max(1, std::min(s.threads, n));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    return image;
}

}  // namespace neumip::reference
