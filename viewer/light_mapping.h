#pragma once
// The light follows the mouse (docs/viewer.md, "Light by mouse"): the window holds a unit disk,
// inscribed in its shorter side and centred; the cursor's point of the disk is lifted
// orthographically onto the upper hemisphere, so the centre is the zenith and the rim the horizon.
// The disk is laid on the ground: its right is the camera's right, its up points away from the
// camera along the ground (so dragging up moves the light behind the object).
#include <glm/glm.hpp>

namespace neumip::viewer {

// Cursor in window coordinates (origin top-left, y down, as GLFW reports them) -> point of the
// unit disk (y up). Cursors outside the disk (window corners, outside the window) are clamped
// onto the rim along the ray from the centre. A window of zero size gives the centre.
glm::vec2 cursorToDisk(glm::vec2 cursor, glm::vec2 windowSize);
// Inverse of cursorToDisk for points of the disk (for the on-screen indicator).
glm::vec2 diskToCursor(glm::vec2 disk, glm::vec2 windowSize);

// Disk point -> unit direction (x right, y ahead, z up) with z = sqrt(1 - |p|²).
glm::vec3 diskToHemisphere(glm::vec2 disk);
// Unit direction with z >= 0 -> its disk point (the xy components).
glm::vec2 hemisphereToDisk(glm::vec3 local);

// The ground frame of a camera at `azimuth` (radians; 0: the camera on +z looking toward -z,
// growing toward +x): right and ahead in world space, world up is +y.
glm::vec3 groundRight(float azimuth);
glm::vec3 groundAhead(float azimuth);

// World direction surface -> light for a cursor.
glm::vec3 cursorToLightDirection(glm::vec2 cursor, glm::vec2 windowSize, float azimuth);
// The disk point of a world light direction (directions below the horizon land on the rim).
glm::vec2 lightDirectionToDisk(glm::vec3 direction, float azimuth);

}  // namespace neumip::viewer
