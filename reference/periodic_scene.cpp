#include "reference/periodic_scene.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace neumip::reference {
namespace {

// Slab of the mesostructure, widened a little so geometry exactly on z = 0 or z = -H is inside.
constexpr float kSlabMargin = 1e-4f;
// Overlap of neighbouring cells' ray intervals (length units, the period is 1): far below the
// sources' overlap past the cell edge (>= half a texel of a 4096² height image, 1.2e-4), far
// above float rounding of coordinates of order 1.
constexpr float kCellOverlap = 1e-5f;
// A ray nearly parallel to the slab may cross many cells; past this many it is taken to escape.
// With |z| >= 1e-3 per unit length and H <= 1 that never happens before 1000 cells.
constexpr int kMaxCells = 1024;

// Embree reports through a C callback, which must not throw; the constructor checks the
// device's error state after building instead.
void embreeError(void*, RTCError code, const char* message) {
    std::fprintf(stderr, "Embree error %d: %s\n", int(code), message ? message : "");
}

}  // namespace

PeriodicScene::PeriodicScene(const MaterialSource& source, int threads) : depth_(source.depth) {
    const std::string config = "threads=" + std::to_string(std::max(threads, 1));
    device_ = rtcNewDevice(config.c_str());
    if (!device_) throw std::runtime_error("cannot create an Embree device");
    rtcSetDeviceErrorFunction(device_, embreeError, nullptr);
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);  // watertight edges between triangles
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (const TriangleMesh& mesh : source.meshes) {
        RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                             3 * sizeof(float), mesh.vertices.size()));
        for (size_t i = 0; i < mesh.vertices.size(); ++i)
            for (int c = 0; c < 3; ++c) v[3 * i + c] = mesh.vertices[i][c];
        auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                3 * sizeof(unsigned), mesh.triangles.size()));
        std::vector<glm::vec3> normals(mesh.triangles.size());
        for (size_t i = 0; i < mesh.triangles.size(); ++i) {
            const glm::uvec3 tri = mesh.triangles[i];
            for (int c = 0; c < 3; ++c) t[3 * i + c] = tri[c];
            const glm::vec3 n = glm::cross(mesh.vertices[tri.y] - mesh.vertices[tri.x], mesh.vertices[tri.z] - mesh.vertices[tri.x]);
            const float len = glm::length(n);
            normals[i] = len > 0.0f ? n / len : glm::vec3(0, 0, 1);
        }
        rtcCommitGeometry(geometry);
        const unsigned id = rtcAttachGeometry(scene_, geometry);
        rtcReleaseGeometry(geometry);
        if (id != normals_.size()) throw std::logic_error("Embree geometry ids are not consecutive");
        normals_.push_back(std::move(normals));
        materials_.push_back(mesh.material);
        triangles_ += mesh.triangles.size();
    }
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw std::runtime_error("Embree failed to build the scene of " + source.name);
}

PeriodicScene::~PeriodicScene() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
}

template <class CellQuery>
bool PeriodicScene::walk(const glm::vec3& o, const glm::vec3& d, float tMax, CellQuery&& query) const {
    // Clip to the slab.
    float t0 = 0.0f, t1 = tMax;
    const float zTop = kSlabMargin, zBottom = -depth_ - kSlabMargin;
    if (d.z != 0.0f) {
        const float ta = (zTop - o.z) / d.z, tb = (zBottom - o.z) / d.z;
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
    } else if (o.z > zTop || o.z < zBottom) {
        return false;
    }
    if (!(t0 < t1)) return false;
    // 2D DDA over unit cells.
    const glm::vec3 start = o + t0 * d;
    int cx = int(std::floor(start.x)), cy = int(std::floor(start.y));
    constexpr float kInf = std::numeric_limits<float>::infinity();
    const int stepX = d.x > 0.0f ? 1 : -1, stepY = d.y > 0.0f ? 1 : -1;
    const float deltaX = d.x != 0.0f ? 1.0f / std::abs(d.x) : kInf;
    const float deltaY = d.y != 0.0f ? 1.0f / std::abs(d.y) : kInf;
    float nextX = d.x != 0.0f ? (float(d.x > 0.0f ? cx + 1 : cx) - o.x) / d.x : kInf;
    float nextY = d.y != 0.0f ? (float(d.y > 0.0f ? cy + 1 : cy) - o.y) / d.y : kInf;
    float cellStart = t0;
    for (int cells = 0; cells < kMaxCells; ++cells) {
        const float cellEnd = std::min({nextX, nextY, t1});
        const float tNear = std::max(t0, cellStart - kCellOverlap);
        const float tFar = std::min(t1, cellEnd + kCellOverlap);
        const glm::vec3 local = o - glm::vec3(float(cx), float(cy), 0.0f);
        if (query(local, tNear, tFar)) return true;
        if (cellEnd >= t1) return false;
        cellStart = cellEnd;
        if (nextX < nextY) {
            cx += stepX;
            nextX += deltaX;
        } else {
            cy += stepY;
            nextY += deltaY;
        }
    }
    return false;
}

bool PeriodicScene::intersect(const glm::vec3& origin, const glm::vec3& direction, float tMax, SurfaceHit& hit) const {
    RTCRayHit rh;
    const bool found = walk(origin, direction, tMax, [&](const glm::vec3& local, float tNear, float tFar) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        rh.ray.org_x = local.x; rh.ray.org_y = local.y; rh.ray.org_z = local.z;
        rh.ray.dir_x = direction.x; rh.ray.dir_y = direction.y; rh.ray.dir_z = direction.z;
        rh.ray.tnear = tNear;
        rh.ray.tfar = tFar;
        rh.ray.mask = ~0u;
        rh.ray.flags = 0;
        rh.ray.time = 0.0f;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &context, &rh);
        return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    });
    if (!found) return false;
    hit.t = rh.ray.tfar;
    hit.position = origin + hit.t * direction;
    hit.normal = normals_[rh.hit.geomID][rh.hit.primID];
    hit.material = materials_[rh.hit.geomID];
    hit.frontFacing = glm::dot(hit.normal, direction) < 0.0f;
    return true;
}

bool PeriodicScene::occluded(const glm::vec3& origin, const glm::vec3& direction, float tMax) const {
    return walk(origin, direction, tMax, [&](const glm::vec3& local, float tNear, float tFar) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRay ray;
        ray.org_x = local.x; ray.org_y = local.y; ray.org_z = local.z;
        ray.dir_x = direction.x; ray.dir_y = direction.y; ray.dir_z = direction.z;
        ray.tnear = tNear;
        ray.tfar = tFar;
        ray.mask = ~0u;
        ray.flags = 0;
        ray.time = 0.0f;
        rtcOccluded1(scene_, &context, &ray);
        return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
    });
}

}  // namespace neumip::reference
