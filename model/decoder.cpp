#include "model/decoder.h"

#include <algorithm>

#include <glm/gtc/constants.hpp>

#include "model/guards.h"
#include "model/mlp.h"

namespace neumip {

float ggxLobe(const float* y, glm::vec3 h) {
    const glm::vec3 n = glm::normalize(glm::vec3(y[9], y[10], 1.0f));
    const float alpha = layout::kLobeMinAlpha + (1.0f - layout::kLobeMinAlpha) * sigmoid(y[11]);
    // t = 1 - c² (1 - α²) as |n × h|² + c² α²: no cancellation near the peak (c → 1), where the
    // first form loses ~ε / α² of t. t >= α²: D stays finite.
    const float a2 = alpha * alpha, c = glm::dot(n, h);
    const glm::vec3 s = glm::cross(n, h);
    const float t = c > 0.0f ? glm::dot(s, s) + c * c * a2 : 1.0f;
    return a2 / (glm::pi<float>() * t * t);
}

glm::vec3 applyHead(Head head, const float* y, bool shadow, glm::vec3 h) {
    if (head == Head::Rgb) return {y[0], y[1], y[2]};
    const bool hasLobe = layout::headHasLobe(head);
    const float lobe = hasLobe ? ggxLobe(y, h) : 0.0f;
    glm::vec3 rgb;
    for (int k = 0; k < 3; ++k) {
        const auto& a = layout::kYuvToRgb[k];
        const float logRadiance = a[0] * y[0] + a[1] * y[1] + a[2] * y[2];
        const float factor = shadow ? layout::kShadowFloor + sigmoid(y[3 + k]) : 1.0f;
        const float lobeTerm = hasLobe ? boundedExp(y[6 + k] + layout::kLobeLogBias) * lobe : 0.0f;
        rgb[k] = std::max(0.0f, (boundedExp(logRadiance) - 1.0f + lobeTerm) * factor);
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
    input.insert(input.end(), latent, latent + m.pyramid.channels);
    const std::vector<float> y = runMlp(m.decoder, std::move(input));
    const glm::vec3 rgb = applyHead(m.head, y.data(), shadow, halfVector(wi, wo));
    return m.decoderLayout.cosineFactored ? rgb * wi.z : rgb;
}

}  // namespace neumip
