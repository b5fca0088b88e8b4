#include "model/decoder.h"

#include <algorithm>

#include "model/guards.h"
#include "model/mlp.h"

namespace neumip {

glm::vec3 applyHead(Head head, const float* y, bool shadow) {
    if (head == Head::Rgb) return {y[0], y[1], y[2]};
    glm::vec3 rgb;
    for (int k = 0; k < 3; ++k) {
        const auto& a = layout::kYuvToRgb[k];
        const float logRadiance = a[0] * y[0] + a[1] * y[1] + a[2] * y[2];
        const float factor = shadow ? layout::kShadowFloor + sigmoid(y[3 + k]) : 1.0f;
        rgb[k] = std::max(0.0f, (boundedExp(logRadiance) - 1.0f) * factor);
    }
    return rgb;
}

void appendDirectionInputs(const DecoderLayout& layout, glm::vec3 wi, glm::vec3 wo, std::vector<float>& out) {
    for (DirectionInput d : layout.directions) {
        glm::vec3 w = d == DirectionInput::Wi ? wi : wo;
        if (d == DirectionInput::Half) w = halfVector(wi, wo);
        out.push_back(w.x);
        out.push_back(w.y);
    }
}

glm::vec3 decode(const Material& m, const float* latent, glm::vec3 wi, glm::vec3 wo, bool shadow) {
    std::vector<float> input;
    appendDirectionInputs(m.decoderLayout, wi, wo, input);
    input.insert(input.end(), latent, latent + m.decoderLayout.latentReads() * m.pyramid.channels);
    const std::vector<float> y = runMlp(m.decoder, std::move(input));
    const glm::vec3 rgb = applyHead(m.head, y.data(), shadow);
    return m.decoderLayout.cosineFactored ? rgb * wi.z : rgb;
}

}  // namespace neumip
