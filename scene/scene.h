#pragma once
// Scene scripts (docs/scene-format.md): parsed into Shots that neumip-capture, neumip-view,
// neumip-reference render and neumip-report share. Parsing validates every key and throws
// SceneError naming the file, the shot and the key.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace neumip {

struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Camera {
    enum class Type { Perspective, Orthographic } type = Type::Perspective;
    glm::vec3 position{0.0f, 2.5f, 2.5f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovDeg = 45.0f;  // perspective: vertical field of view
    float extent = 2.0f;   // orthographic: full height of the view, world units

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;  // GL clip space, near/far fitted to the unit scene
    float nearPlane() const;  // distance along the view direction (both camera types)
    float farPlane() const;
};

struct Light {
    enum class Type { Directional, Point } type = Type::Directional;
    glm::vec3 direction{0.0f, 1.0f, 0.0f};  // directional: surface -> light, unit length
    glm::vec3 position{0.0f, 3.0f, 0.0f};   // point
    float intensity = 1.0f;  // directional: irradiance; point: radiant intensity (I / d²)
};

enum class ShotMode { Mesh, Flat };
enum class ShotView { Radiance, Level, Offset, Latent, Constant };  // Constant: the benchmark floor

struct Shot {
    std::string name;
    std::filesystem::path material;  // resolved against the scene file's folder
    ShotMode mode = ShotMode::Mesh;
    std::string mesh = "plane";      // "plane", "sphere" or a resolved .obj path
    int width = 512;
    int height = 512;
    glm::vec2 uvScale{1.0f};
    glm::dvec2 uvOffset{0.0};  // periods added after scaling (any size: only its fraction is used)
    Camera camera;
    Light light;
    float exposure = 0.0f;
    bool offset = true;
    bool shadow = true;
    ShotView view = ShotView::Radiance;
    int latentChannel = 0;
    glm::vec2 wi{0.0f};  // flat mode
    glm::vec2 wo{0.0f};
    float level = 0.0f;
    glm::vec3 background{0.0f};
    std::filesystem::path output;    // resolved; empty when not given
    int frames = 1;

    nlohmann::json toJson(const std::filesystem::path& relativeTo) const;  // round-trips
};

// Reads a scene file (one shot or {"defaults", "shots"}).
std::vector<Shot> loadScene(const std::filesystem::path& file);
// Parses one shot object; `baseDir` resolves relative paths, `where` prefixes errors.
Shot parseShot(const nlohmann::json& object, const std::filesystem::path& baseDir, const std::string& where);

}  // namespace neumip
