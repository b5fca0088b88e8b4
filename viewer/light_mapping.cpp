#include "viewer/light_mapping.h"

#include <algorithm>
#include <cmath>

namespace neumip::viewer {

glm::vec2 cursorToDisk(glm::vec2 cursor, glm::vec2 windowSize) {
    const float radius = 0.5f * std::min(windowSize.x, windowSize.y);
    if (!(radius > 0.0f)) return glm::vec2(0.0f);
    glm::vec2 p((cursor.x - 0.5f * windowSize.x) / radius, (0.5f * windowSize.y - cursor.y) / radius);
    const float r = glm::length(p);
    if (r > 1.0f) p /= r;
    return p;
}

glm::vec2 diskToCursor(glm::vec2 disk, glm::vec2 windowSize) {
    const float radius = 0.5f * std::min(windowSize.x, windowSize.y);
    return {0.5f * windowSize.x + disk.x * radius, 0.5f * windowSize.y - disk.y * radius};
}

glm::vec3 diskToHemisphere(glm::vec2 disk) {
    // A point clamped onto the rim has |p| = 1 only to a few float ulps, and sqrt(1 - |p|²) turns
    // an ulp (6e-8) into 2.4e-4: points that close to the rim are put on it, so the rim is
    // exactly the horizon and never below it.
    constexpr float kRim = 1.0f - 1e-6f;
    const float r = glm::length(disk);
    if (r >= kRim) return {disk.x / r, disk.y / r, 0.0f};
    return {disk.x, disk.y, std::sqrt(1.0f - r * r)};
}

glm::vec2 hemisphereToDisk(glm::vec3 local) {
    glm::vec2 p(local.x, local.y);
    const float r = glm::length(p);
    if (local.z < 0.0f && r > 0.0f) return p / r;
    return r > 1.0f ? p / r : p;
}

glm::vec3 groundRight(float azimuth) { return {std::cos(azimuth), 0.0f, -std::sin(azimuth)}; }
glm::vec3 groundAhead(float azimuth) { return {-std::sin(azimuth), 0.0f, -std::cos(azimuth)}; }

glm::vec3 cursorToLightDirection(glm::vec2 cursor, glm::vec2 windowSize, float azimuth) {
    const glm::vec3 local = diskToHemisphere(cursorToDisk(cursor, windowSize));
    return local.x * groundRight(azimuth) + local.y * groundAhead(azimuth) + local.z * glm::vec3(0.0f, 1.0f, 0.0f);
}

glm::vec2 lightDirectionToDisk(glm::vec3 direction, float azimuth) {
    const glm::vec3 d = glm::normalize(direction);
    return hemisphereToDisk({glm::dot(d, groundRight(azimuth)), glm::dot(d, groundAhead(azimuth)), d.y});
}

}  // namespace neumip::viewer
