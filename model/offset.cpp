#include "model/offset.h"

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

glm::vec2 offsetUv(const OffsetModule& offset, glm::vec2 uv, float level, glm::vec3 wo, float* depth) {
    glm::vec2 lookup = uv;
    for (int step = 0; step < offset.steps; ++step) {
        const float r = offsetDepth(offset, lookup, level, wo);
        lookup = uv + r * glm::vec2(wo.x, wo.y) / offsetCosine(wo.z, offset.minCos);
        if (depth) *depth = r;
    }
    return lookup;
}

}  // namespace neumip
