#include "viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace neumip::viewer {

OrbitCamera OrbitCamera::fromCamera(const Camera& camera) {
    OrbitCamera o;
    o.lens = camera;
    o.target = camera.target;
    const glm::vec3 d = camera.position - camera.target;
    o.distance = std::clamp(glm::length(d), kMinDistance, kMaxDistance);
    if (glm::length(d) > 0.0f) {
        const glm::vec3 n = glm::normalize(d);
        o.elevation = std::clamp(std::asin(std::clamp(n.y, -1.0f, 1.0f)), -kMaxElevation, kMaxElevation);
        // Straight above or below, the azimuth is the one the camera's up points away from.
        const glm::vec2 ground = glm::length(glm::vec2(n.x, n.z)) > 1e-6f ? glm::vec2(n.x, n.z)
                                                                         : -glm::vec2(camera.up.x, camera.up.z) * glm::sign(n.y);
        o.azimuth = glm::length(ground) > 0.0f ? std::atan2(ground.x, ground.y) : 0.0f;
    }
    return o;
}

glm::vec3 OrbitCamera::position() const {
    const float c = std::cos(elevation);
    return target + distance * glm::vec3(c * std::sin(azimuth), std::sin(elevation), c * std::cos(azimuth));
}

Camera OrbitCamera::camera() const {
    Camera c = lens;
    c.target = target;
    c.position = position();
    c.up = {0.0f, 1.0f, 0.0f};
    return c;
}

void OrbitCamera::orbit(glm::vec2 pixels) {
    azimuth = std::remainder(azimuth - pixels.x * kRadiansPerPixel, 2.0f * float(M_PI));
    elevation = std::clamp(elevation + pixels.y * kRadiansPerPixel, -kMaxElevation, kMaxElevation);
}

void OrbitCamera::zoom(float steps) {
    const float factor = std::exp2(-steps / kZoomStepsPerOctave);
    distance = std::clamp(distance * factor, kMinDistance, kMaxDistance);
    if (lens.type == Camera::Type::Orthographic) lens.extent = std::clamp(lens.extent * factor, 1e-3f, 2.0f * kMaxDistance);
}

void OrbitCamera::pan(glm::vec2 pixels, float viewportHeight) {
    if (!(viewportHeight > 0.0f)) return;
    const float viewHeight = lens.type == Camera::Type::Perspective
                                 ? 2.0f * distance * std::tan(0.5f * glm::radians(lens.fovDeg))
                                 : lens.extent;
    const float worldPerPixel = viewHeight / viewportHeight;
    const glm::vec3 forward = glm::normalize(target - position());
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(right, forward);
    // The scene moves with the cursor, so the camera moves against it.
    target += worldPerPixel * (-pixels.x * right + pixels.y * up);
}

}  // namespace neumip::viewer
