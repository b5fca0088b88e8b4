#include "reference/surface_features.h"

#include <cmath>
#include <limits>

#include "reference/brdf.h"
#include "reference/footprint_image.h"
#include "reference/periodic_scene.h"
#include "reference/random.h"
#include "reference/transport.h"

namespace neumip::reference {

Texture surfaceFeatures(const MaterialSource& source, const SurfaceFeatureOptions& o) {
    const PeriodicScene scene(source, o.threads);
    const int n = o.resolution, m = o.samplesPerAxis;
    const int C = int(kSurfaceFeatureNames.size());
    Texture out;
    out.size = n;
    out.channels = C;
    out.texels.assign(size_t(n) * n * C, 0.0f);
    const float H = std::max(source.depth, 1e-6f);
    forEachRow(n, o.threads, [&](int j, RayCounter&) {
        for (int i = 0; i < n; ++i) {
            std::array<double, kSurfaceFeatureNames.size()> sum{};
            Random random(hashKey(o.seed, uint64_t(j) * n + i));
            for (int sy = 0; sy < m; ++sy)
                for (int sx = 0; sx < m; ++sx) {
                    const float u = (i + (sx + random.uniform()) / m) / n;
                    const float v = (j + (sy + random.uniform()) / m) / n;
                    SurfaceHit hit;
                    if (!scene.intersect({u, v, 0.0f}, {0.0f, 0.0f, -1.0f}, std::numeric_limits<float>::infinity(), hit) ||
                        !hit.frontFacing)
                        continue;  // a hole: every feature stays 0
                    const glm::vec3 albedo = source.materials[hit.material].at(glm::vec2(hit.position)).albedo;
                    const Frame frame(hit.normal);
                    const glm::vec3 p = hit.position + kRayOffset * hit.normal;
                    int escaped = 0;
                    for (int k = 0; k < o.visibilityRays; ++k) {
                        const float xi0 = random.uniform(), xi1 = random.uniform();
                        const glm::vec3 local = sampleCosineHemisphere(xi0, xi1);
                        if (!scene.occluded(p, frame.toWorld(local), std::numeric_limits<float>::infinity())) ++escaped;
                    }
                    sum[0] += 1.0 + hit.position.z / H;
                    sum[1] += hit.normal.x;
                    sum[2] += hit.normal.y;
                    for (int c = 0; c < 3; ++c) sum[3 + c] += albedo[c];
                    sum[6] += o.visibilityRays > 0 ? double(escaped) / o.visibilityRays : 1.0;
                }
            for (int c = 0; c < C; ++c) out.at(i, j, c) = float(sum[c] / (m * m));
        }
    }, nullptr);
    return out;
}

}  // namespace neumip::reference
