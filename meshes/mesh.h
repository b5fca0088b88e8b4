#pragma once
// Triangle meshes with a tangent frame per vertex (docs/conventions.md, "Local frames").
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace neumip {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 tangent;  // direction of increasing u
    glm::vec2 uv;
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  // triangles
    // > 0: the mesh is closed and convex, its faces counter-clockwise seen from outside, and it
    // lies within this radius of the origin. A camera whose near plane leaves that ball whole
    // then sees every back face behind a front face, so a draw may cull them. 0: not known.
    float convexRadius = 0.0f;
};

// [-1,1]² in the XZ plane, normal +y, u along +x, v along -z: uv (0,0) at (-1, 0, 1).
Mesh makePlane();
// Unit sphere, poles on y. u = φ/2π (φ from +z toward +x), v = (latitude + π/2)/π; the tangent
// (cos φ, 0, -sin φ) is defined at the poles (one pole vertex per segment) and across the seam.
Mesh makeSphere(int segments = 64, int rings = 32);
// "plane", "sphere" or a Wavefront OBJ path (positions, normals and uv required; tangents are
// computed from the uv layout). Throws std::runtime_error naming the file and line.
Mesh loadMesh(const std::string& nameOrPath);

}  // namespace neumip
