// Reference renders of the plane agree with the texture-space images of datasets: seen from
// straight above with an orthographic camera whose image is exactly the plane, pixel (i, r) is
// texel (i, r) and the pixel filter (σ = 0.5 pixels) is the footprint σ0 = 0.5 texels. This
// checks u along +x, v along -z, the light's mapping into the local frame, and (with
// uv_scale 2) that depth scales with the period.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "reference/footprint_image.h"
#include "reference/scene_render.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

// Over the pixels at least `border` pixels inside the image.
double rmsDifference(const Image& a, const Image& b, int border = 0) {
    double sum = 0.0;
    int count = 0;
    for (int r = border; r < a.height - border; ++r)
        for (int i = border; i < a.width - border; ++i, ++count)
            for (int c = 0; c < 3; ++c) sum += std::pow(double(a.at(i, r, c)) - b.at(i, r, c), 2.0);
    return std::sqrt(sum / (3.0 * count));
}

// The pixel filter reaches 3σ = 1.5 pixels: pixels nearer the image's (and the mesh's) edge
// also see the background.
constexpr int kBorder = 2;

// tile(image, n): the image repeated n x n times.
Image tiled(const Image& image, int n) {
    Image out(image.width * n, image.height * n, 3);
    for (int r = 0; r < out.height; ++r)
        for (int i = 0; i < out.width; ++i)
            for (int c = 0; c < 3; ++c) out.at(i, r, c) = image.at(i % image.width, r % image.height, c);
    return out;
}

TEST(SceneRender, TopDownOrthographicPlaneIsTheTextureSpaceImage) {
    const auto dir = testing::temporaryFolder("scene_render");
    // A ridge along v at u in [0.5, 0.75) and a smaller box: shadows make the light's direction
    // and the image's orientation visible.
    const auto height = testing::writeHeightImage(dir / "h.exr", 64, [](float u, float v) {
        const bool ridge = u >= 0.5f && u < 0.75f, box = u < 0.25f && v >= 0.6f && v < 0.8f;
        return (ridge || box) ? 1.0f : 0.0f;
    });
    const MaterialSource source = testing::whiteLambertHeightfield(height, 0.15f);
    const PeriodicScene scene(source, 2);
    const glm::vec3 wi = glm::normalize(glm::vec3(0.5f, -0.4f, 0.75f));  // local frame

    Shot shot;
    shot.name = "top";
    shot.width = shot.height = 32;
    shot.camera.type = Camera::Type::Orthographic;
    shot.camera.position = {0.0f, 3.0f, 0.0f};
    shot.camera.target = {0.0f, 0.0f, 0.0f};
    shot.camera.up = {0.0f, 0.0f, -1.0f};  // image up = -z = +v
    shot.camera.extent = 2.0f;             // the image is the plane [-1, 1]²
    shot.light.type = Light::Type::Directional;
    shot.light.direction = {wi.x, wi.z, -wi.y};  // local (x, y, z) = world (x, -z, y)
    RenderOptions o;
    o.spp = 256;
    o.bounces = 0;
    o.threads = 2;
    o.progress = false;

    FootprintSettings s;
    s.resolution = 32;
    s.spp = 256;
    s.bounces = 0;
    s.threads = 2;
    const Image footprint = renderFootprintImage(scene, source, wi, {0, 0, 1}, s);
    s.key = 1;
    const Image footprintAgain = renderFootprintImage(scene, source, wi, {0, 0, 1}, s);
    // Noise of one image: rms of two independent renders / sqrt(2).
    const double noise = rmsDifference(footprint, footprintAgain) / std::sqrt(2.0);

    for (float uvScale : {1.0f, 2.0f}) {
        shot.uvScale = glm::vec2(uvScale);
        shot.width = shot.height = int(32 * uvScale);  // 32 pixels per period either way
        const Image render = renderShot(shot, scene, source, o, 7);
        for (int r = kBorder; r < render.height - kBorder; ++r)
            for (int i = kBorder; i < render.width - kBorder; ++i) ASSERT_EQ(render.at(i, r, 3), 1.0f);  // on the mesh
        EXPECT_LT(render.at(0, 0, 3), 1.0f);  // the corner pixel's filter reaches past the mesh
        const Image expected = tiled(footprint, int(uvScale));
        // Two independent estimates of the same pixels: rms difference sqrt(2) · noise. The pixel
        // filter is truncated at 3σ, the footprint is not: a 0.3 % weight difference, far below
        // the noise. 1.25 x leaves a margin of > 10 times the rms estimate's own spread (~2 %).
        EXPECT_LT(rmsDifference(render, expected, kBorder), 1.25 * std::sqrt(2.0) * noise) << "uv_scale " << uvScale;
        // Control: the same image mirrored in v is far off (the shadows differ).
        Image mirrored = expected;
        for (int r = 0; r < mirrored.height; ++r)
            for (int i = 0; i < mirrored.width; ++i)
                for (int c = 0; c < 3; ++c) mirrored.at(i, r, c) = expected.at(i, mirrored.height - 1 - r, c);
        EXPECT_GT(rmsDifference(render, mirrored, kBorder), 10 * noise) << "uv_scale " << uvScale;
    }
}

TEST(SceneRender, TrainedFolderNamesItsSource) {
    const auto dir = testing::temporaryFolder("scene_render_source");
    std::filesystem::create_directories(dir / "sources");
    std::filesystem::create_directories(dir / "materials/x.neumip");
    std::ofstream(dir / "sources/x.json") << R"({"kind": "wool"})";
    std::ofstream(dir / "materials/x.neumip/material.json") << R"({"training": {"source": "sources/x.json"}})";
    // Relative to the repository root, two folders above the material: found by the walk upward.
    EXPECT_EQ(resolveSourcePath(dir / "materials/x.neumip"), std::filesystem::absolute(dir / "sources/x.json"));
    std::ofstream(dir / "materials/x.neumip/material.json") << R"({"training": {}})";
    try {
        resolveSourcePath(dir / "materials/x.neumip");
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("training.source"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace neumip::reference
