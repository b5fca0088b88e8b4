#pragma once
// A material source: the mesostructure geometry of one period and its per-point BRDF
// parameters, read from a JSON file (docs/material-sources.md). Loading validates everything
// and throws SourceError naming the file and the field.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "reference/brdf.h"

namespace neumip::reference {

struct SourceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A BRDF parameter over one period: a constant, or an N x N image stored v-up (row j is centred
// at v = (j + 0.5) / N), sampled bilinearly with wrap-around.
struct ParameterField {
    glm::vec3 constant{0.0f};
    int size = 0;       // 0: constant
    int channels = 0;   // 1 or 3
    std::vector<float> texels;

    static ParameterField uniform(glm::vec3 value) { ParameterField f; f.constant = value; return f; }
    glm::vec3 at(glm::vec2 uv) const;
};

struct SurfaceMaterial {
    ParameterField albedo = ParameterField::uniform(glm::vec3(1.0f));
    ParameterField specular = ParameterField::uniform(glm::vec3(0.0f));
    ParameterField f0 = ParameterField::uniform(glm::vec3(0.04f));
    ParameterField roughness = ParameterField::uniform(glm::vec3(0.5f));
    // uv: the point's (x, y) in periods; fields wrap, so any uv is valid.
    BrdfParameters at(glm::vec2 uv) const;
};

// Triangles of one period (local frame of NEUMIP.md §2: x = u, y = v, z up, top plane z = 0),
// wound counter-clockwise seen from outside, so (v1 - v0) x (v2 - v0) points out.
struct TriangleMesh {
    std::vector<glm::vec3> vertices;
    std::vector<glm::uvec3> triangles;
    int material = 0;  // index into MaterialSource::materials
};

struct MaterialSource {
    std::string name;
    std::string kind;
    std::filesystem::path file;   // where it was read from (empty if built in memory)
    float depth = 0.0f;           // H: the mesostructure lies in -H <= z <= 0
    std::vector<SurfaceMaterial> materials;
    std::vector<TriangleMesh> meshes;
    nlohmann::json description;   // the parsed JSON, for provenance
};

MaterialSource loadSource(const std::filesystem::path& file);
// Parses a source object; relative image paths resolve against `baseDir`, errors start with `where`.
MaterialSource parseSource(const nlohmann::json& object, const std::filesystem::path& baseDir, const std::string& where);

}  // namespace neumip::reference
