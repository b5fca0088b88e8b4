#include "classic/classic_bake.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "reference/periodic_scene.h"

namespace neumip {

ClassicMaterial bakeClassic(const reference::MaterialSource& source, int resolution, int raysPerAxis) {
    if (resolution < 1 || (resolution & (resolution - 1)) != 0)
        throw std::invalid_argument(fmt::format("classic maps: resolution must be a power of two, got {}", resolution));
    if (raysPerAxis < 1) throw std::invalid_argument("classic maps: at least one ray per texel");
    if (!(source.depth > 0.0f)) throw std::invalid_argument("classic maps: the source '" + source.name + "' has no depth");
    const reference::PeriodicScene scene(source, 1);
    const float H = source.depth;
    Texture level0{resolution, kClassicChannels, std::vector<float>(size_t(resolution) * resolution * kClassicChannels, 0.0f)};
    const float weight = 1.0f / float(raysPerAxis * raysPerAxis);
    for (int j = 0; j < resolution; ++j)
        for (int i = 0; i < resolution; ++i) {
            glm::vec3 albedo{0.0f}, normal{0.0f}, f0{0.0f};
            float height = 0.0f, specular = 0.0f, roughness = 0.0f;
            for (int b = 0; b < raysPerAxis; ++b)
                for (int a = 0; a < raysPerAxis; ++a) {
                    const glm::vec2 uv((i + (a + 0.5f) / raysPerAxis) / resolution, (j + (b + 0.5f) / raysPerAxis) / resolution);
                    // From just above the top plane straight down: the first surface is what a
                    // height map can describe (overhangs of yarn are flattened onto it).
                    const float above = 1e-3f * H;
                    reference::SurfaceHit hit;
                    reference::BrdfParameters p;
                    glm::vec3 n(0.0f, 0.0f, 1.0f);
                    float h = 0.0f;
                    if (scene.intersect({uv, above}, {0.0f, 0.0f, -1.0f}, H + 2.0f * above, hit)) {
                        h = std::clamp(1.0f + hit.position.z / H, 0.0f, 1.0f);
                        n = hit.normal.z >= 0.0f ? hit.normal : -hit.normal;
                        p = source.materials.at(hit.material).at(uv);
                    } else {  // nothing below (a source with holes): black floor at z = -H
                        p.albedo = glm::vec3(0.0f);
                    }
                    albedo += weight * p.albedo;
                    height += weight * h;
                    normal += weight * n;
                    specular += weight * p.specular;
                    f0 += weight * p.f0;
                    roughness += weight * p.roughness;
                }
            const float length = glm::length(normal);
            normal = length > 0.0f ? normal / length : glm::vec3(0.0f, 0.0f, 1.0f);
            float* t = &level0.at(i, j, 0);
            for (int c = 0; c < 3; ++c) {
                t[kClassicAlbedo + c] = std::clamp(albedo[c], 0.0f, 1.0f);
                t[kClassicNormal + c] = normal[c];
                t[kClassicF0 + c] = std::clamp(f0[c], 0.0f, 1.0f);
            }
            t[kClassicHeight] = height;
            t[kClassicSpecular] = std::clamp(specular, 0.0f, 1.0f);
            t[kClassicRoughness] = std::clamp(roughness, 0.0f, 1.0f);
        }
    ClassicMaterial m;
    m.name = source.name;
    m.depth = H;
    m.maps = buildMipChain(level0, int(std::log2(resolution)) + 1);
    validateClassicMaterial(m, "classic maps of '" + source.name + "'");
    return m;
}

}  // namespace neumip
