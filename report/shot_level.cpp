#include "report/shot_level.h"

#include <cmath>
#include <limits>

#include "scene/footprint.h"

namespace neumip {
namespace {

double cosTilt(const Shot& shot) {
    const glm::dvec3 forward = glm::normalize(glm::dvec3(shot.camera.target - shot.camera.position));
    return std::abs(forward.y);  // the plane's normal is +y
}

}  // namespace

double planeTexelsPerPixel(const Shot& shot, int resolution) {
    if (shot.mode != ShotMode::Mesh || shot.mesh != "plane" || shot.camera.type != Camera::Type::Orthographic || shot.height <= 0)
        return std::numeric_limits<double>::quiet_NaN();
    const double texelsPerUnit = resolution * double(std::max(shot.uvScale.x, shot.uvScale.y)) / 2.0;
    return double(shot.camera.extent) / shot.height / cosTilt(shot) * texelsPerUnit;
}

float planeShotLevel(const Shot& shot, const Material& material) {
    const double rho = planeTexelsPerPixel(shot, material.pyramid.resolution);
    return pyramidLevel(float(kPixelFilterSigma * rho), material.baseRadius, material.pyramid.levelCount());
}

double planeTiltDegrees(const Shot& shot) { return std::acos(std::min(1.0, cosTilt(shot))) * 180.0 / M_PI; }

}  // namespace neumip
