#pragma once
// Ray queries against the infinite periodic patch: the geometry of one period, built once into
// an Embree scene, repeated with period 1 in x and y. A ray is walked cell by cell (a 2D DDA over
// the unit cells it crosses inside the slab -H <= z <= 0) and intersected in each cell's local
// frame, so grazing rays and shadow rays see the neighbouring tiles however far they travel.
// Invariant of every source: its meshes cover the period's surface inside the unit cell
// completely, with a small overlap past the cell's edges (heightfields: half a texel; yarn
// tubes: swept 0.02 periods further than their section reaches), so the cells' slightly
// overlapping ray intervals leave no crack (tests/reference/periodicity_test.cpp).
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "reference/source.h"

namespace neumip::reference {

struct SurfaceHit {
    float t = 0.0f;
    glm::vec3 position{0.0f};  // global (not wrapped)
    glm::vec3 normal{0.0f};    // unit, outward (front side of the triangle)
    int material = -1;
    bool frontFacing = true;
};

class PeriodicScene {
public:
    PeriodicScene(const MaterialSource& source, int threads);
    ~PeriodicScene();
    PeriodicScene(const PeriodicScene&) = delete;
    PeriodicScene& operator=(const PeriodicScene&) = delete;

    // Nearest hit along origin + t·direction (direction unit), t in [0, tMax).
    bool intersect(const glm::vec3& origin, const glm::vec3& direction, float tMax, SurfaceHit& hit) const;
    // True if anything blocks the ray before tMax.
    bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tMax) const;

    float depth() const { return depth_; }
    size_t triangleCount() const { return triangles_; }

private:
    template <class CellQuery>
    bool walk(const glm::vec3& origin, const glm::vec3& direction, float tMax, CellQuery&& query) const;

    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    float depth_ = 0.0f;
    size_t triangles_ = 0;
    std::vector<std::vector<glm::vec3>> normals_;  // per geometry, per triangle
    std::vector<int> materials_;                   // per geometry
};

}  // namespace neumip::reference
