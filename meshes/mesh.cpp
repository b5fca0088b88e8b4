#include "meshes/mesh.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace neumip {

Mesh makePlane() {
    Mesh m;
    const glm::vec3 n(0, 1, 0), t(1, 0, 0);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const glm::vec2 uv{float(i), float(j)};
            m.vertices.push_back({glm::vec3(2.0f * uv.x - 1.0f, 0.0f, 1.0f - 2.0f * uv.y), n, t, uv});
        }
    m.indices = {0, 1, 3, 0, 3, 2};
    return m;
}

Mesh makeSphere(int segments, int rings) {
    Mesh m;
    constexpr float pi = 3.14159265358979f;
    for (int r = 0; r <= rings; ++r) {
        const float v = float(r) / float(rings);
        const float latitude = (v - 0.5f) * pi;
        for (int s = 0; s <= segments; ++s) {
            // Pole rows: each vertex sits at the middle of its segment so the fan is symmetric.
            const bool pole = r == 0 || r == rings;
            const float u = (float(s) + (pole ? 0.5f : 0.0f)) / float(segments);
            const float phi = 2.0f * pi * u;
            const glm::vec3 p(std::cos(latitude) * std::sin(phi), std::sin(latitude), std::cos(latitude) * std::cos(phi));
            const glm::vec3 normal = pole ? glm::vec3(0.0f, r == 0 ? -1.0f : 1.0f, 0.0f) : glm::normalize(p);
            m.vertices.push_back({pole ? normal : p, normal, glm::vec3(std::cos(phi), 0.0f, -std::sin(phi)), glm::vec2(u, v)});
        }
    }
    const uint32_t row = uint32_t(segments + 1);
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = r * row + s, b = a + 1, c = a + row, d = c + 1;
            if (r == 0) m.indices.insert(m.indices.end(), {a, d, c});              // fan around the south pole
            else if (r == rings - 1) m.indices.insert(m.indices.end(), {a, b, c});  // fan around the north pole
            else m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    m.convexRadius = 1.0f;  // the vertices lie on the unit sphere; the faces, inside it
    return m;
}

namespace {

Mesh loadObj(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file + ": mesh file not found");
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    Mesh m;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream s(line);
        std::string tag;
        s >> tag;
        auto fail = [&](const std::string& what) {
            throw std::runtime_error(fmt::format("{}:{}: {}", file, number, what));
        };
        if (tag == "v" || tag == "vn") {
            glm::vec3 p;
            if (!(s >> p.x >> p.y >> p.z)) fail("expected three numbers");
            (tag == "v" ? positions : normals).push_back(p);
        } else if (tag == "vt") {
            glm::vec2 t;
            if (!(s >> t.x >> t.y)) fail("expected two numbers");
            uvs.push_back(t);
        } else if (tag == "f") {
            std::vector<uint32_t> face;
            for (std::string corner; s >> corner;) {
                int vi = 0, ti = 0, ni = 0;
                if (std::sscanf(corner.c_str(), "%d/%d/%d", &vi, &ti, &ni) != 3)
                    fail("faces need position/uv/normal indices (v/vt/vn)");
                auto resolve = [&](int i, size_t count) {
                    const long k = i > 0 ? i - 1 : long(count) + i;
                    if (k < 0 || size_t(k) >= count) fail(fmt::format("index {} out of range", i));
                    return size_t(k);
                };
                m.vertices.push_back({positions[resolve(vi, positions.size())], glm::normalize(normals[resolve(ni, normals.size())]),
                                      glm::vec3(0.0f), uvs[resolve(ti, uvs.size())]});
                face.push_back(uint32_t(m.vertices.size() - 1));
            }
            if (face.size() < 3) fail("a face needs at least three corners");
            for (size_t k = 1; k + 1 < face.size(); ++k) m.indices.insert(m.indices.end(), {face[0], face[k], face[k + 1]});
        }
    }
    if (m.indices.empty()) throw std::runtime_error(file + ": no faces");
    // Tangent per vertex: the direction of increasing u, accumulated over its triangles.
    for (size_t k = 0; k < m.indices.size(); k += 3) {
        Vertex& a = m.vertices[m.indices[k]];
        Vertex& b = m.vertices[m.indices[k + 1]];
        Vertex& c = m.vertices[m.indices[k + 2]];
        const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20f) continue;
        const glm::vec3 t = (e1 * d2.y - e2 * d1.y) / det;
        a.tangent += t;
        b.tangent += t;
        c.tangent += t;
    }
    return m;
}

}  // namespace

Mesh loadMesh(const std::string& nameOrPath) {
    if (nameOrPath == "plane") return makePlane();
    if (nameOrPath == "sphere") return makeSphere();
    return loadObj(nameOrPath);
}

}  // namespace neumip
