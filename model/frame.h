#pragma once
// Local shading frame from an interpolated normal and tangent (glsl/frame.glsl mirrors it).
#include <cmath>

#include <glm/glm.hpp>

namespace neumip {

struct Frame {
    glm::vec3 x, y, z;  // tangent (increasing u), bitangent (increasing v), normal
    glm::vec3 toLocal(glm::vec3 w) const { return {glm::dot(w, x), glm::dot(w, y), glm::dot(w, z)}; }
};

// Gram-Schmidt; when the tangent is (nearly) parallel to the normal, or zero, any perpendicular is
// used, so no axis is ever zero (the seed's to_local returned a zero axis at the poles).
inline Frame tangentFrame(glm::vec3 normal, glm::vec3 tangent) {
    const glm::vec3 n = glm::normalize(normal);
    glm::vec3 t = tangent - n * glm::dot(n, tangent);
    if (glm::dot(t, t) < 1e-12f) {
        const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        t = axis - n * glm::dot(n, axis);
    }
    t = glm::normalize(t);
    return {t, glm::cross(n, t), n};
}

}  // namespace neumip
