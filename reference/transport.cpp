#include "reference/transport.h"

#include <limits>
#include <numbers>

namespace neumip::reference {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

}  // namespace

bool PatchLight::toward(const glm::vec3& p, glm::vec3& wi, float& distance, float& irradiance) const {
    if (type == Type::Directional) {
        wi = direction;
        distance = std::numeric_limits<float>::infinity();
        irradiance = intensity;
    } else {
        const glm::vec3 d = position - p;
        distance = glm::length(d);
        if (!(distance > 0.0f)) return false;
        wi = d / distance;
        const float worldDistance = distance / periodsPerUnit;
        irradiance = intensity / (worldDistance * worldDistance);
    }
    return wi.z > 0.0f;
}

glm::vec3 tracePath(const PeriodicScene& scene, const MaterialSource& source, glm::vec3 origin, glm::vec3 direction,
                    const PatchLight& light, int bounces, PixelSampler& sampler, RayCounter& counter) {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    glm::vec3 radiance(0.0f), throughput(1.0f);
    for (int depth = 0;; ++depth) {
        SurfaceHit hit;
        ++counter.rays;
        if (!scene.intersect(origin, direction, kInf, hit)) break;  // escaped: no other light
        if (!hit.frontFacing) break;  // inside a solid: no light reaches there
        const Frame frame(hit.normal);
        const glm::vec3 wo = frame.toLocal(-direction);
        if (wo.z <= 0.0f) break;
        const BrdfParameters brdf = source.materials[hit.material].at(glm::vec2(hit.position));
        const glm::vec3 p = hit.position + kRayOffset * hit.normal;
        glm::vec3 wi;
        float distance, irradiance;
        if (light.toward(p, wi, distance, irradiance)) {
            const glm::vec3 wiLocal = frame.toLocal(wi);
            if (wiLocal.z > 0.0f) {
                ++counter.rays;
                if (!scene.occluded(p, wi, distance))
                    radiance += throughput * (kPi * irradiance * wiLocal.z) * evaluateBrdf(brdf, wiLocal, wo);
            }
        }
        if (depth == bounces) break;
        float xi0, xi1, xi2;
        sampler.nextBrdf(xi0, xi1, xi2);
        const BrdfSample s = sampleBrdf(brdf, wo, xi0, xi1, xi2);
        if (s.weight == glm::vec3(0.0f)) break;
        throughput *= s.weight;
        origin = p;
        direction = glm::normalize(frame.toWorld(s.wi));
    }
    return radiance;
}

}  // namespace neumip::reference
