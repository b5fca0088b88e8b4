#pragma once
// One image of one period in texture space: pixel (i, r) of an R x R image (top row first,
// v up) holds M(u, σ, ωi, ωo) at the texel centre u = ((i + 0.5)/R, 1 - (r + 0.5)/R), averaged
// over a Gaussian footprint of standard deviation σ texels on the top plane z = 0: each sample
// starts at u + σ/R · (g1, g2), g ~ N(0, 1), and travels along -ωo into the mesostructure.
#include <cstdint>
#include <functional>

#include "imaging/image.h"
#include "reference/transport.h"

namespace neumip::reference {

struct FootprintSettings {
    int resolution = 256;
    double sigma = 0.5;   // texels of this resolution
    int spp = 16;
    int bounces = 1;
    int threads = 1;
    uint64_t key = 0;     // seeds the image's samples; pixel (i, r) uses hashKey(key, i, r)
    // u offset in periods added to every pixel centre (0 for datasets; tests shift by a period)
    glm::dvec2 shift{0.0};
};

// `rowDone(rays)` is called after each row (from any thread) with the rays that row traced.
Image renderFootprintImage(const PeriodicScene& scene, const MaterialSource& source, const glm::vec3& wi,
                           const glm::vec3& wo, const FootprintSettings& settings,
                           const std::function<void(uint64_t)>& rowDone = {});

// Standard normal pair by Box-Muller from two uniforms in [0, 1).
glm::vec2 gaussianPair(Random& random);

}  // namespace neumip::reference
