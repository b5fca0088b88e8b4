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
    SamplerKind sampler = SamplerKind::Sobol;
    // u offset in periods added to every pixel centre (0 for datasets; tests shift by a period)
    glm::dvec2 shift{0.0};
};

// `rowDone(rays)` is called after each row (from any thread) with the rays that row traced.
Image renderFootprintImage(const PeriodicScene& scene, const MaterialSource& source, const glm::vec3& wi,
                           const glm::vec3& wo, const FootprintSettings& settings,
                           const std::function<void(uint64_t)>& rowDone = {});

// M at one footprint: the mean of `spp` paths whose origins are u + sigmaPeriods · g on z = 0,
// g ~ N(0, 1)² (the sampler's first 2D point through Box-Muller), travelling along -wo, lit by
// `light`; the samples of the pixel whose key is `pixelKey`.
glm::dvec3 estimateFootprint(const PeriodicScene& scene, const MaterialSource& source, const glm::dvec2& u,
                             double sigmaPeriods, const glm::vec3& wo, const PatchLight& light, int spp, int bounces,
                             SamplerKind sampler, uint64_t pixelKey, RayCounter& counter);

// Standard normal pair by Box-Muller from a point of [0, 1)².
glm::vec2 gaussianPair(const glm::dvec2& xi);
inline glm::vec2 gaussianPair(Random& random) {
    const double a = random.uniformDouble();
    return gaussianPair(glm::dvec2(a, random.uniformDouble()));
}

// Calls row(r, counter) for r = 0 .. rows - 1 on `threads` threads (rows taken in turn),
// then rowDone(rays of that row) if given.
void forEachRow(int rows, int threads, const std::function<void(int, RayCounter&)>& row,
                const std::function<void(uint64_t)>& rowDone = {});

}  // namespace neumip::reference
