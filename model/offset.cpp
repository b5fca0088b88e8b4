#include "model/offset.h"

#include <cmath>

#include "model/guards.h"
#include "model/mlp.h"
#include "model/pyramid.h"

namespace neumip {

float offsetDepth(const OffsetModule& offset, glm::vec2 uv, float level, glm::vec3 wo) {
    std::vector<float> input(offset.texture.channels + 2);
    samplePyramid(offset.texture, uv, level, input.data());
    input[offset.texture.channels] = wo.x;
    input[offset.texture.channels + 1] = wo.y;
    return runMlp(offset.network, std::move(input))[0];
}

namespace {

// docs/conventions.md, "The offset march": the first depth t_j = D j / N at which the ray
// u0 - t d lies below the surface depth s(u) = D sigmoid(F_off(u)), refined by the secant of the
// bracketing pair. s < D everywhere, so t_N = D always ends the march.
glm::vec2 marchedUv(const OffsetModule& offset, glm::vec2 uv, float level, glm::vec3 wo, float* depth) {
    const OffsetModule::March& march = *offset.march;
    const glm::vec2 d = glm::vec2(wo.x, wo.y) / offsetCosine(wo.z, offset.minCos);
    const float stepDepth = march.depth / float(march.samples);
    auto surface = [&](float t) {
        return march.depth / (1.0f + std::exp(-offsetDepth(offset, uv - t * d, level, wo)));
    };
    float previousRay = 0.0f, previousSurface = surface(0.0f);
    float hit = march.depth;
    for (int j = 1; j <= march.samples; ++j) {
        const float ray = float(j) * stepDepth;  // not accumulated: the last sample lands on D exactly
        const float s = surface(ray);
        if (ray >= s) {
            const float above = previousSurface - previousRay, below = ray - s;  // above > 0, below >= 0
            hit = previousRay + stepDepth * above / (above + below);
            break;
        }
        previousRay = ray;
        previousSurface = s;
    }
    if (depth) *depth = -hit;  // r, the sign of the fixed-point steps' depth
    return uv - hit * d;
}

}  // namespace

glm::vec2 offsetUv(const OffsetModule& offset, glm::vec2 uv, float level, glm::vec3 wo, float* depth) {
    if (offset.march) return marchedUv(offset, uv, level, wo, depth);
    glm::vec2 lookup = uv;
    for (int step = 0; step < offset.steps; ++step) {
        const float r = offsetDepth(offset, lookup, level, wo);
        lookup = uv + r * glm::vec2(wo.x, wo.y) / offsetCosine(wo.z, offset.minCos);
        if (depth) *depth = r;
    }
    return lookup;
}

}  // namespace neumip
