// Scene scripts and meshes: defaults and overrides, strict keys, round trip, and the frames the
// conventions promise (docs/conventions.md): plane orientation, sphere poles and seam, OBJ.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "meshes/mesh.h"
#include "model/frame.h"
#include "scene/scene.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path write(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / "neumip-scene-test";
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

TEST(Scene, DefaultsAreOverriddenPerShotAndPathsResolveAgainstTheFile) {
    const fs::path file = write("two.json", R"({"defaults": {"material": "m.neumip", "width": 64, "exposure": 1},
        "shots": [{"output": "a.png"}, {"output": "b.exr", "width": 32, "mode": "flat", "wi": [0.5, 0], "level": 1.5}]})");
    const std::vector<Shot> shots = loadScene(file);
    ASSERT_EQ(shots.size(), 2u);
    EXPECT_EQ(shots[0].width, 64);
    EXPECT_EQ(shots[1].width, 32);
    EXPECT_EQ(shots[1].exposure, 1.0f);
    EXPECT_EQ(shots[0].material, file.parent_path() / "m.neumip");
    EXPECT_EQ(shots[1].mode, ShotMode::Flat);
    EXPECT_EQ(shots[1].name, "b");
}

TEST(Scene, ToJsonRoundTrips) {
    const fs::path file = write("one.json", R"({"material": "m.neumip", "mesh": "sphere", "uv_scale": [2, 3], "uv_offset": [10000.25, 0.5],
        "camera": {"type": "orthographic", "position": [0, 3, 0], "up": [0, 0, -1], "extent": 1.5},
        "light": {"type": "point", "position": [1, 2, 3], "intensity": 4}, "offset": false, "view": "latent", "latent_channel": 3,
        "output": "x.png"})");
    const Shot a = loadScene(file).front();
    const fs::path again = write("again.json", a.toJson(file.parent_path()).dump());
    const Shot b = loadScene(again).front();
    EXPECT_EQ(b.toJson(file.parent_path()), a.toJson(file.parent_path()));
    EXPECT_EQ(b.camera.type, Camera::Type::Orthographic);
    EXPECT_EQ(b.light.type, Light::Type::Point);
    EXPECT_EQ(b.uvOffset.x, 10000.25);
    EXPECT_EQ(b.latentChannel, 3);
}

TEST(Scene, ErrorsNameFileShotAndKey) {
    const struct { const char* text; const char* mention; } cases[] = {
        {R"({"material": "m", "widht": 3})", "\"widht\": unknown key"},
        {R"({"shots": [{"material": "m"}, {"material": "m", "mode": "flaat"}]})", "field \"shots[1].mode\""},
        {R"({"material": "m", "light": {"type": "spot"}})", "light.type"},
        {R"({"material": "m", "wi": [0.9, 0.9], "mode": "flat"})", "\"wi\""},
        {R"({"material": "m", "camera": {"fov_deg": 0}})", "camera.fov_deg"},
        {R"({"material": "m", "width": -1})", "\"width\""},
        {R"({"mesh": "plane"})", "\"material\": missing"},
        {R"({"material": "m", "mesh": "cube.stl"})", "\"mesh\""},
    };
    for (const auto& c : cases) {
        const fs::path file = write("bad.json", c.text);
        try {
            loadScene(file);
            ADD_FAILURE() << "accepted: " << c.text;
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(c.mention), std::string::npos) << e.what();
        }
    }
}

TEST(Meshes, PlaneFollowsTheConventions) {
    const Mesh plane = makePlane();
    for (const Vertex& v : plane.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
        EXPECT_EQ(v.tangent, glm::vec3(1, 0, 0));
        EXPECT_FLOAT_EQ(v.position.x, 2.0f * v.uv.x - 1.0f);   // u along +x
        EXPECT_FLOAT_EQ(v.position.z, 1.0f - 2.0f * v.uv.y);   // v along -z
    }
    const Frame f = tangentFrame(plane.vertices[0].normal, plane.vertices[0].tangent);
    EXPECT_EQ(f.y, glm::vec3(0, 0, -1)) << "local y = increasing v = world -z";
}

TEST(Meshes, SphereFrameIsDefinedAtThePolesAndContinuousAcrossTheSeam) {
    const Mesh sphere = makeSphere(16, 8);
    for (const Vertex& v : sphere.vertices) {
        ASSERT_NEAR(glm::length(v.position), 1.0f, 1e-5f);
        ASSERT_NEAR(glm::length(v.tangent), 1.0f, 1e-5f) << "tangent at uv " << v.uv.x << "," << v.uv.y;
        ASSERT_NEAR(glm::dot(v.tangent, v.normal), 0.0f, 1e-5f);
        const Frame f = tangentFrame(v.normal, v.tangent);
        // y = z × x points north (increasing v) wherever the sphere is not at a pole.
        if (std::abs(v.normal.y) < 0.99f) ASSERT_GT(f.y.y, 0.0f);
    }
    // Seam: the vertices at u = 0 and u = 1 sit at the same place with the same frame.
    for (size_t k = 0; k < sphere.vertices.size(); ++k) {
        const Vertex& a = sphere.vertices[k];
        if (a.uv.x != 0.0f) continue;
        const Vertex& b = sphere.vertices[k + 16];
        ASSERT_EQ(b.uv.x, 1.0f);
        EXPECT_NEAR(glm::distance(a.position, b.position), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::distance(a.tangent, b.tangent), 0.0f, 1e-5f);
    }
}

TEST(Meshes, ObjWithTangentsFromUvAndClearErrors) {
    const fs::path quad = write("quad.obj", "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 1 0\n"
                                            "f 1/1/1 2/2/1 3/3/1 4/4/1\n");
    const Mesh m = loadMesh(quad.string());
    EXPECT_EQ(m.indices.size(), 6u);
    for (const Vertex& v : m.vertices) EXPECT_GT(glm::normalize(v.tangent).x, 0.99f) << "u runs along +x";
    const fs::path bad = write("bad.obj", "v 0 0 0\nf 1/1/1 2/2/2 3/3/3\n");
    try {
        loadMesh(bad.string());
        ADD_FAILURE();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.obj:2"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace neumip
