#include "model/decoder.h"

#include <algorithm>

#include "model/guards.h"
#include "model/mlp.h"

namespace neumip {

glm::vec3 applyHead(Head head, const float* y, bool shadow) {
    if (head == Head::Rgb) return {y[0], y[1], y[2]};
    const float Y = y[0], U = y[1], V = y[2];
    const glm::vec3 logRgb(Y + 1.13983f * V, Y - 0.39465f * U - 0.58060f * V, Y + 2.03211f * U);
    glm::vec3 rgb;
    for (int k = 0; k < 3; ++k) {
        const float factor = shadow ? 0.1f + sigmoid(y[3 + k]) : 1.0f;
        rgb[k] = std::max(0.0f, (boundedExp(logRgb[k]) - 1.0f) * factor);
    }
    return rgb;
}

glm::vec3 decode(const Material& m, const float* latent, glm::vec3 wi, glm::vec3 wo, bool shadow) {
    std::vector<float> input{wi.x, wi.y, wo.x, wo.y};
    input.insert(input.end(), latent, latent + m.pyramid.channels);
    const std::vector<float> y = runMlp(m.decoder, std::move(input));
    return applyHead(m.head, y.data(), shadow);
}

}  // namespace neumip
