#pragma once
// The surface BRDF of the mesostructure: a mixture of a Lambert lobe and a GGX microfacet lobe
// (Smith masking-shadowing, Schlick Fresnel), see docs/material-sources.md:
//   f = (1 - ks) ρ / π  +  ks F(ωi·h) D(h) G2(ωi, ωo) / (4 cosθi cosθo).
// Each lobe reflects at most all incident energy (ρ <= 1, F <= 1, G2 <= G1), so the mixture
// with weights (1 - ks) and ks does too: energy conserving for parameters in [0, 1].
// All directions are in a frame whose z is the surface normal.
#include <glm/glm.hpp>

namespace neumip::reference {

struct BrdfParameters {
    glm::vec3 albedo{1.0f};      // ρ, diffuse reflectance
    float specular = 0.0f;       // ks, weight of the GGX lobe
    glm::vec3 f0{0.04f};         // Schlick reflectance at normal incidence
    float roughness = 0.5f;      // GGX α
};

// f(ωi, ωo), zero unless both are above the surface.
glm::vec3 evaluateBrdf(const BrdfParameters& p, const glm::vec3& wi, const glm::vec3& wo);

struct BrdfSample {
    glm::vec3 wi{0.0f};
    glm::vec3 weight{0.0f};  // f · cosθi / pdf; zero when the sample is below the surface
};

// A direction around +z with density cosθ / π (Malley's method) from (xi0, xi1) in [0, 1)².
glm::vec3 sampleCosineHemisphere(float xi0, float xi1);
// Draws ωi from the mixture (1 - ks) · cosine + ks · (D(h) cosθh reflected about h).
BrdfSample sampleBrdf(const BrdfParameters& p, const glm::vec3& wo, float xi0, float xi1, float xi2);
// Density of sampleBrdf's ωi (solid angle).
float brdfPdf(const BrdfParameters& p, const glm::vec3& wi, const glm::vec3& wo);

// Orthonormal frame around a unit normal.
struct Frame {
    glm::vec3 x, y, z;
    explicit Frame(const glm::vec3& n);
    glm::vec3 toLocal(const glm::vec3& v) const { return {glm::dot(v, x), glm::dot(v, y), glm::dot(v, z)}; }
    glm::vec3 toWorld(const glm::vec3& v) const { return v.x * x + v.y * y + v.z * z; }
};

}  // namespace neumip::reference
