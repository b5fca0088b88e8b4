#include "reference/brdf.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace neumip::reference {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

float ggxD(float cosH, float alpha) {
    const float a2 = alpha * alpha;
    const float t = cosH * cosH * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * t * t);
}

// Smith G1 of GGX for a direction at cosine c to the normal.
float smithG1(float c, float alpha) {
    const float a2 = alpha * alpha;
    return 2.0f * c / (c + std::sqrt(a2 + (1.0f - a2) * c * c));
}

glm::vec3 schlick(const glm::vec3& f0, float cosD) {
    const float m = 1.0f - std::clamp(cosD, 0.0f, 1.0f);
    const float m2 = m * m;
    return f0 + (glm::vec3(1.0f) - f0) * (m2 * m2 * m);
}

}  // namespace

Frame::Frame(const glm::vec3& n) : z(n) {
    // Duff et al. 2017 branchless basis: continuous except on the sign flip of n.z.
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    x = {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
    y = {b, sign + n.y * n.y * a, -n.y};
}

glm::vec3 evaluateBrdf(const BrdfParameters& p, const glm::vec3& wi, const glm::vec3& wo) {
    if (wi.z <= 0.0f || wo.z <= 0.0f) return glm::vec3(0.0f);
    glm::vec3 f = (1.0f - p.specular) * p.albedo / kPi;
    if (p.specular > 0.0f) {
        const glm::vec3 h = glm::normalize(wi + wo);
        const float alpha = std::max(p.roughness, 1e-4f);  // α = 0 is a delta lobe, not supported
        const float g2 = smithG1(wi.z, alpha) * smithG1(wo.z, alpha);
        f += p.specular * schlick(p.f0, glm::dot(wi, h)) * (ggxD(h.z, alpha) * g2 / (4.0f * wi.z * wo.z));
    }
    return f;
}

float brdfPdf(const BrdfParameters& p, const glm::vec3& wi, const glm::vec3& wo) {
    if (wi.z <= 0.0f || wo.z <= 0.0f) return 0.0f;
    float pdf = (1.0f - p.specular) * wi.z / kPi;
    if (p.specular > 0.0f) {
        const glm::vec3 h = glm::normalize(wi + wo);
        const float alpha = std::max(p.roughness, 1e-4f);
        pdf += p.specular * ggxD(h.z, alpha) * h.z / (4.0f * std::max(glm::dot(wo, h), 1e-8f));
    }
    return pdf;
}

glm::vec3 sampleCosineHemisphere(float xi0, float xi1) {
    const float r = std::sqrt(xi0), phi = 2.0f * kPi * xi1;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - xi0))};
}

BrdfSample sampleBrdf(const BrdfParameters& p, const glm::vec3& wo, float xi0, float xi1, float xi2) {
    BrdfSample s;
    if (wo.z <= 0.0f) return s;
    if (xi0 < p.specular) {
        // Half vector with density D(h) cosθh: tan²θh = α² ξ / (1 - ξ).
        const float alpha = std::max(p.roughness, 1e-4f);
        const float tan2 = alpha * alpha * xi1 / std::max(1.0f - xi1, 1e-8f);
        const float cosH = 1.0f / std::sqrt(1.0f + tan2);
        const float sinH = std::sqrt(std::max(0.0f, 1.0f - cosH * cosH));
        const float phi = 2.0f * kPi * xi2;
        const glm::vec3 h{sinH * std::cos(phi), sinH * std::sin(phi), cosH};
        s.wi = 2.0f * glm::dot(wo, h) * h - wo;
    } else {
        s.wi = sampleCosineHemisphere(xi1, xi2);
    }
    if (s.wi.z <= 0.0f) return s;
    const float pdf = brdfPdf(p, s.wi, wo);
    if (pdf > 0.0f) s.weight = evaluateBrdf(p, s.wi, wo) * s.wi.z / pdf;
    return s;
}

}  // namespace neumip::reference
