#include "reference/woven_yarn.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace neumip::reference {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A tube (open at its ends) around the curve centre(s), with a section of half-axes
// (width, thickness) along the side and up vectors of the curve's frame. The frame's side
// vector comes from `side(s)`, made orthogonal to the tangent.
// The rings sit at s = k / perPeriod for k in [-extra, perPeriod + extra], so the rings one
// period apart are the same ring translated: the tessellation itself is periodic, and a point
// on a facet near one cell edge lies on the same facet seen from the neighbouring cell.
void sweepTube(const std::function<glm::vec3(float)>& centre, const std::function<glm::vec3(float)>& side,
               float width, float thickness, int perPeriod, int extra, int ring, TriangleMesh& mesh) {
    const unsigned first = unsigned(mesh.vertices.size());
    const int segments = perPeriod + 2 * extra;
    for (int k = 0; k <= segments; ++k) {
        const float s = float(k - extra) / float(perPeriod);
        const float ds = 1e-3f;
        const glm::vec3 c = centre(s);
        const glm::vec3 t = glm::normalize(centre(s + ds) - centre(s - ds));
        glm::vec3 sv = side(s);
        sv = glm::normalize(sv - glm::dot(sv, t) * t);
        const glm::vec3 up = glm::cross(sv, t);  // (side, up, tangent) is right-handed
        for (int r = 0; r < ring; ++r) {
            const float phi = 2.0f * kPi * r / ring;
            mesh.vertices.push_back(c + width * std::cos(phi) * sv + thickness * std::sin(phi) * up);
        }
    }
    for (int k = 0; k < segments; ++k)
        for (int r = 0; r < ring; ++r) {
            const unsigned a = first + k * ring + r, b = first + (k + 1) * ring + r;
            const unsigned a1 = first + k * ring + (r + 1) % ring, b1 = first + (k + 1) * ring + (r + 1) % ring;
            // tangent x (d/dφ) points out of the tube
            mesh.triangles.push_back({a, b, b1});
            mesh.triangles.push_back({a, b1, a1});
        }
}

}  // namespace

void makeWeave(const WeaveOptions& o, MaterialSource& source) {
    // Geometry (periods): yarn half-width w, half-thickness t, crossing amplitude a; a >= t keeps
    // a yarn passing over another clear of it at the crossing.
    const bool twisted = o.twisted;
    const float plyRadius = 0.085f, plyOffset = 0.1f;  // twisted: three plies just touching
    const float w = twisted ? plyOffset + plyRadius : 0.22f;
    const float t = twisted ? plyOffset + plyRadius : 0.09f;
    const float a = twisted ? 0.2f : 0.1f;
    const float zc = -(a + t);
    source.depth = 2.0f * (a + t);
    // Sweep past the period on both ends. Every point of a section lies within max(w, t) of the
    // centre, so a margin of max(w, t) + 0.02 leaves the open tube ends outside the cell and
    // the surface inside it complete (the sections are tilted where the yarn climbs: a margin
    // smaller than the section leaves a hole at the cell's edge).
    const float margin = std::max(w, t) + 0.02f;
    const int perPeriod = twisted ? 96 * o.twist : 192;  // segments per period (96 per twist turn)
    const int extra = int(std::ceil(margin * perPeriod));
    const int ring = twisted ? 28 : 32;

    source.materials.clear();
    auto lambert = [](glm::vec3 albedo) {
        SurfaceMaterial m;
        m.albedo = ParameterField::uniform(albedo);
        m.specular = ParameterField::uniform(glm::vec3(0.06f));  // faint sheen of the fibres
        m.roughness = ParameterField::uniform(glm::vec3(0.4f));
        return m;
    };
    source.materials.push_back(lambert(o.backingAlbedo));  // 0: backing
    const int plies = twisted ? o.plies : 1;
    // Plies of one yarn differ slightly in shade, so the twist is visible.
    for (int yarnKind = 0; yarnKind < 2; ++yarnKind)
        for (int p = 0; p < plies; ++p) {
            const glm::vec3 base = yarnKind == 0 ? o.warpAlbedo : o.weftAlbedo;
            source.materials.push_back(lambert(base * (1.0f - 0.12f * p)));
        }

    TriangleMesh backing;
    backing.material = 0;
    const float lo = -margin, hi = 1.0f + margin, z = -source.depth;
    backing.vertices = {{lo, lo, z}, {hi, lo, z}, {hi, hi, z}, {lo, hi, z}};
    backing.triangles = {{0, 1, 2}, {0, 2, 3}};
    source.meshes.push_back(backing);

    for (int yarnKind = 0; yarnKind < 2; ++yarnKind)      // 0: warp (along v), 1: weft (along u)
        for (int k = 0; k < 2; ++k) {
            const float across = 0.25f + 0.5f * k;
            // Warp k is high over weft k and low over the other; weft k the opposite.
            const float sign = yarnKind == 0 ? 1.0f : -1.0f;
            auto centre = [=](float s) {
                const float z = zc + sign * a * std::cos(2.0f * kPi * (s - across));
                return yarnKind == 0 ? glm::vec3(across, s, z) : glm::vec3(s, across, z);
            };
            auto yarnSide = [=](float) { return yarnKind == 0 ? glm::vec3(1, 0, 0) : glm::vec3(0, -1, 0); };
            for (int p = 0; p < plies; ++p) {
                TriangleMesh mesh;
                mesh.material = 1 + yarnKind * plies + p;
                if (!twisted) {
                    sweepTube(centre, yarnSide, w, t, perPeriod, extra, ring, mesh);
                } else {
                    const float phase = 2.0f * kPi * p / plies;
                    const float turns = float(o.twist);
                    auto plyCentre = [=](float s) {
                        const float ds = 1e-3f;
                        const glm::vec3 c = centre(s);
                        const glm::vec3 tan = glm::normalize(centre(s + ds) - centre(s - ds));
                        glm::vec3 sv = yarnSide(s);
                        sv = glm::normalize(sv - glm::dot(sv, tan) * tan);
                        const glm::vec3 up = glm::cross(sv, tan);
                        const float psi = phase + 2.0f * kPi * turns * s;
                        return c + plyOffset * (std::cos(psi) * sv + std::sin(psi) * up);
                    };
                    auto plySide = [=](float s) { return plyCentre(s) - centre(s); };  // radial
                    sweepTube(plyCentre, plySide, plyRadius, plyRadius, perPeriod, extra, ring, mesh);
                }
                source.meshes.push_back(std::move(mesh));
            }
        }
}

}  // namespace neumip::reference
