#include "model/evaluate.h"

#include <algorithm>

#include <cmath>

#include "material/layout.h"
#include "model/decoder.h"
#include "model/guards.h"
#include "model/light_read.h"
#include "model/offset.h"
#include "model/pyramid.h"
#include "scene/footprint.h"

namespace neumip {

glm::vec3 evaluateAtLevel(const Material& m, glm::vec2 uv, float level, glm::vec3 wi, glm::vec3 wo,
                          const EvalOptions& options) {
    if (!(wi.z > 0.0f) || !(wo.z > 0.0f)) return glm::vec3(0.0f);  // also false for NaN
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y) || std::isnan(level)) return glm::vec3(0.0f);
    glm::vec2 lookup = uv;
    float depth = 0.0f;
    if (options.offset && m.offset) {
        const float offsetLevel = std::clamp(level, 0.0f, float(m.offset->texture.levelCount() - 1));
        lookup = offsetUv(*m.offset, uv, offsetLevel, wo, &depth);
    }
    float latent[(1 + layout::kMaxLightReads) * layout::kMaxLatentChannels];
    samplePyramid(m.pyramid, lookup, level, latent);
    if (const auto& light = m.decoderLayout.lightRead)
        for (size_t k = 0; k < light->scales.size(); ++k)
            samplePyramid(m.pyramid, lightReadUv(light->scales[k], light->minCos, lookup, depth, wi), level,
                          latent + (k + 1) * m.pyramid.channels);
    return finiteOrZero(decode(m, latent, wi, wo, options.shadow));
}

glm::vec3 evaluate(const Material& m, const Query& q, const EvalOptions& options) {
    return evaluateAtLevel(m, q.uv, pyramidLevel(q.sigma, m.baseRadius, m.pyramid.levelCount()), q.wi, q.wo, options);
}

}  // namespace neumip
