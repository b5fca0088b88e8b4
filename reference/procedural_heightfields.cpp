#include "reference/procedural_heightfields.h"

#include <algorithm>
#include <cmath>

#include "reference/periodic_noise.h"

namespace neumip::reference {
namespace {

// Rescales the heights to span [0, 1] exactly, so the top of the relief touches z = 0 and the
// deepest point z = -H.
void normaliseHeights(Heightfield& field) {
    const auto [lo, hi] = std::minmax_element(field.heights.begin(), field.heights.end());
    const float low = *lo, range = std::max(*hi - *lo, 1e-12f);
    for (float& h : field.heights) h = (h - low) / range;
}

float smoothstep(float a, float b, float x) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

}  // namespace

ProceduralHeightfield makeCliff(int n, uint64_t seed) {
    ProceduralHeightfield out;
    Heightfield& field = out.field;
    field.size = n;
    field.heights.resize(size_t(n) * n);
    ParameterField albedo;
    albedo.size = n;
    albedo.channels = 3;
    albedo.texels.resize(size_t(n) * n * 3);
    constexpr int kStrata = 5;  // terraces over the full relief
    std::vector<float> pigment(size_t(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float x = (i + 0.5f) / n, y = (j + 0.5f) / n;
            const float base = 0.5f + 0.5f * periodicFbm(x, y, 3, 5, 0.5f, seed);
            // Terraces: flat ledges with steep risers (the fraction raised to a high power), then
            // fine fractal roughness on top.
            const float g = std::clamp(base, 0.0f, 1.0f) * kStrata;
            const float riser = std::pow(g - std::floor(g), 5.0f);
            const float terraced = (std::floor(g) + riser) / kStrata;
            const float detail = periodicFbm(x, y, 16, 4, 0.55f, seed + 101);
            field.heights[size_t(j) * n + i] = 0.7f * terraced + 0.3f * base + 0.06f * detail;
            pigment[size_t(j) * n + i] = 0.5f + 0.5f * periodicFbm(x, y, 8, 4, 0.6f, seed + 202);
        }
    normaliseHeights(field);
    const glm::vec3 dark{0.28f, 0.22f, 0.17f}, light{0.72f, 0.66f, 0.55f}, rust{0.62f, 0.36f, 0.20f};
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const size_t k = size_t(j) * n + i;
            const float h = field.heights[k];
            glm::vec3 c = glm::mix(dark, light, smoothstep(0.2f, 0.8f, pigment[k]));
            // Alternate strata carry iron staining; crevices are darker.
            const int stratum = std::min(int(h * kStrata), kStrata - 1);
            if (stratum % 2 == 1) c = glm::mix(c, rust, 0.45f);
            c *= 0.55f + 0.45f * smoothstep(0.0f, 0.35f, h);
            for (int ch = 0; ch < 3; ++ch) albedo.texels[k * 3 + ch] = c[ch];
        }
    out.material.albedo = albedo;
    out.material.specular = ParameterField::uniform(glm::vec3(0.05f));
    out.material.f0 = ParameterField::uniform(glm::vec3(0.04f));
    out.material.roughness = ParameterField::uniform(glm::vec3(0.5f));
    return out;
}

ProceduralHeightfield makeSpecularBumps(int n, uint64_t seed, float roughness, glm::vec3 f0) {
    ProceduralHeightfield out;
    Heightfield& field = out.field;
    field.size = n;
    field.heights.resize(size_t(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float x = (i + 0.5f) / n, y = (j + 0.5f) / n;
            field.heights[size_t(j) * n + i] = periodicFbm(x, y, 4, 3, 0.45f, seed);
        }
    normaliseHeights(field);
    out.material.albedo = ParameterField::uniform(f0);
    out.material.specular = ParameterField::uniform(glm::vec3(1.0f));
    out.material.f0 = ParameterField::uniform(f0);
    out.material.roughness = ParameterField::uniform(glm::vec3(roughness));
    return out;
}

}  // namespace neumip::reference
