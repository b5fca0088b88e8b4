#pragma once
// Orbit camera around a target with world up +y: right-drag orbits, scroll zooms, middle-drag
// or the arrow keys pan (docs/viewer.md, "Camera"). It converts to and from the scene's Camera,
// so a scene file's view is kept exactly until the user moves it.
#include <glm/glm.hpp>

#include "scene/scene.h"

namespace neumip::viewer {

struct OrbitCamera {
    static constexpr float kMaxElevation = 1.5533430f;  // 89°: the view never looks along its up
    static constexpr float kMinDistance = 0.05f;
    static constexpr float kMaxDistance = 1000.0f;      // far enough that a unit sphere is ~1 pixel
    static constexpr float kRadiansPerPixel = 0.01f;     // orbit speed
    static constexpr float kZoomStepsPerOctave = 4.0f;   // four scroll steps halve the distance

    glm::vec3 target{0.0f};
    float distance = 1.0f;
    float azimuth = 0.0f;    // radians; 0: camera on +z of the target, growing toward +x
    float elevation = 0.0f;  // radians above the target's horizontal plane
    Camera lens;             // type, field of view and extent; position/target/up come from above

    static OrbitCamera fromCamera(const Camera& camera);
    Camera camera() const;
    glm::vec3 position() const;

    // Drag by `pixels` (x right, y down): right moves the camera left around the target (the
    // object turns with the mouse), down raises it. Elevation is clamped to ±kMaxElevation.
    void orbit(glm::vec2 pixels);
    // `steps` > 0 zooms in: distance (and an orthographic extent) times 2^(-steps/kZoomStepsPerOctave).
    void zoom(float steps);
    // Moves target and camera in the view plane so that the point under the cursor follows a drag
    // of `pixels` in a viewport `viewportHeight` pixels high.
    void pan(glm::vec2 pixels, float viewportHeight);
};

}  // namespace neumip::viewer
