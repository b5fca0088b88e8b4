// The sphere in reference renders: the mesh's own uv and tangent frame (docs/conventions.md),
// the period shrinking with uv_scale, the light mapped into each point's frame (a flat white
// Lambert patch gives n · l), alpha the coverage of the unit disk's image, and scales that
// would stretch the mesostructure refused.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "reference/scene_render.h"
#include "test_sources.h"

namespace neumip::reference {
namespace {

constexpr double kPi = std::numbers::pi;

struct Hit {
    bool hit;
    glm::vec3 origin, direction;
    PatchLight light;
};

Hit enter(glm::dvec3 from, glm::dvec3 to, glm::dvec2 scale, const Light& light = Light()) {
    Hit h;
    h.hit = enterUnitSphere(from, glm::normalize(to - from), scale, glm::dvec2(0.0), light, h.origin, h.direction, h.light);
    return h;
}

TEST(SphereRender, UvAndFrameOfTheMesh) {
    // u = φ/2π (φ from +z toward +x), v = (latitude + π/2)/π, tangent (cos φ, 0, -sin φ), north.
    const Hit front = enter({0, 0, 3}, {0, 0, 0}, {1, 1});  // (0, 0, 1): φ = 0, v = 0.5
    ASSERT_TRUE(front.hit);
    EXPECT_NEAR(front.origin.x, 0.0f, 1e-6f);
    EXPECT_NEAR(front.origin.y, 0.5f, 1e-6f);
    EXPECT_NEAR(front.direction.z, -1.0f, 1e-6f);
    const Hit side = enter({3, 0.3, 0}, {0, 0.3, 0}, {1, 1});  // φ = π/2: u = 0.25, above the equator
    ASSERT_TRUE(side.hit);
    EXPECT_NEAR(side.origin.x, 0.25f, 1e-6f);
    EXPECT_NEAR(side.origin.y, float((std::asin(0.3) + kPi / 2) / kPi), 1e-6f);
    // A ray going north (+y) along the surface's tangent plane reads +y in the local frame; one
    // going along +x at (0, 0, 1) reads +x (the tangent).
    const Hit north = enter({0, -0.9, 3.85}, {0, 0, 1}, {1, 1});  // meets (0, 0, 1) going north
    EXPECT_GT(north.direction.y, 0.0f);
    EXPECT_NEAR(north.direction.x, 0.0f, 1e-6f);
    const Hit east = enter({-0.9, 0, 3.85}, {0, 0, 1}, {1, 1});  // meets (0, 0, 1) going +x
    EXPECT_GT(east.direction.x, 0.0f);
    EXPECT_NEAR(east.direction.y, 0.0f, 1e-6f);
    // The pole: a frame, no NaN.
    const Hit pole = enter({0, 3, 0}, {0, 0, 0}, {1, 1});
    ASSERT_TRUE(pole.hit);
    EXPECT_NEAR(pole.origin.y, 0.0f, 1e-6f);  // v = 1, one period: reduced to 0
    EXPECT_NEAR(pole.direction.z, -1.0f, 1e-6f);
    EXPECT_FALSE(enter({0, 3, 0}, {1.2, 0, 0}, {1, 1}).hit);  // passes beside the sphere
}

TEST(SphereRender, PeriodShrinksWithUvScale) {
    // At φ = π/4 on the equator (u = 1/8, v = 1/2): texture (su/8, sv/2), reduced to a period.
    const glm::dvec3 p(std::sin(kPi / 4), 0.0, std::cos(kPi / 4));
    for (glm::dvec2 scale : {glm::dvec2(2, 1), glm::dvec2(6, 3), glm::dvec2(12, 6)}) {
        const Hit h = enter(3.0 * p, p, scale);
        ASSERT_TRUE(h.hit);
        const double u = scale.x / 8, v = scale.y / 2;
        EXPECT_NEAR(h.origin.x, float(u - std::floor(u)), 1e-5f) << scale.x;
        EXPECT_NEAR(h.origin.y, float(v - std::floor(v)), 1e-5f) << scale.y;
    }
}

TEST(SphereRender, FlatWhiteLambertIsNDotL) {
    const auto dir = testing::temporaryFolder("sphere_flat");
    const MaterialSource source = testing::whiteLambertHeightfield(testing::writeHeightImage(dir / "h.exr", 8, [](float, float) { return 0.5f; }), 0.1f);
    const PeriodicScene scene(source, 1);
    Light light;
    light.direction = glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f));
    light.intensity = 2.0f;
    Light point;
    point.type = Light::Type::Point;
    point.position = {1.5f, 2.0f, 2.5f};
    point.intensity = 5.0f;
    Random random(3);
    for (int k = 0; k < 200; ++k) {
        const glm::dvec3 target(0.9 * (2 * random.uniformDouble() - 1), 0.9 * (2 * random.uniformDouble() - 1), 0.0);
        for (const Light& l : {light, point}) {
            const glm::dvec3 from(0.3, 0.2, 4.0);
            const Hit h = enter(from, target, {4, 2}, l);
            if (!h.hit) continue;
            // The hit point, to compute n · l in the world.
            const glm::dvec3 d = glm::normalize(target - from);
            const double b = glm::dot(from, d), t = -b - std::sqrt(b * b - (glm::dot(from, from) - 1.0));
            const glm::dvec3 n = from + t * d;
            double expected;
            if (l.type == Light::Type::Directional) {
                expected = 2.0 * std::max(0.0, glm::dot(n, glm::dvec3(l.direction)));
            } else {
                const glm::dvec3 toLight = glm::dvec3(l.position) - n;
                const double r = glm::length(toLight);
                expected = 5.0 / (r * r) * std::max(0.0, glm::dot(n, toLight / r));
            }
            PixelSampler sampler(SamplerKind::Sobol, uint64_t(k));
            sampler.startSample(0);
            sampler.next2D();
            RayCounter counter;
            const glm::vec3 m = tracePath(scene, source, h.origin, h.direction, h.light, 1, sampler, counter);
            EXPECT_NEAR(m.x, expected, 2e-5) << k;
        }
    }
}

Shot sphereShot() {
    Shot shot;
    shot.name = "sphere";
    shot.mesh = "sphere";
    shot.width = shot.height = 48;
    shot.uvScale = {4.0f, 2.0f};
    shot.camera.type = Camera::Type::Orthographic;
    shot.camera.position = {0.0f, 0.0f, 3.0f};
    shot.camera.extent = 3.0f;  // 16 pixels per world unit: the disk has radius 16 pixels
    return shot;
}

TEST(SphereRender, AlphaIsTheDiskAndBadScalesAreRefused) {
    const auto dir = testing::temporaryFolder("sphere_alpha");
    const MaterialSource source = testing::whiteLambertHeightfield(testing::writeHeightImage(dir / "h.exr", 8, [](float, float) { return 0.5f; }), 0.1f);
    const PeriodicScene scene(source, 1);
    RenderOptions o;
    o.spp = 16;
    o.bounces = 0;
    o.progress = false;
    Shot shot = sphereShot();
    const Image image = renderShot(shot, scene, source, o, 1);
    int inside = 0, both = 0, either = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            const double r = std::hypot(x + 0.5 - 24.0, y + 0.5 - 24.0);  // pixels from the centre
            const float alpha = image.at(x, y, 3);
            if (r < 16.0 - 1.5) EXPECT_EQ(alpha, 1.0f) << x << " " << y;  // the filter reaches 3σ = 1.5 pixels
            if (r > 16.0 + 1.5) EXPECT_EQ(alpha, 0.0f) << x << " " << y;
            const bool disk = r < 16.0, covered = alpha > 0.5f;
            inside += disk;
            both += disk && covered;
            either += disk || covered;
        }
    EXPECT_GT(double(both) / either, 0.97) << inside;  // a 16-pixel disk: the edge pixels are a tenth
    shot.uvScale = {2.0f, 2.0f};
    try {
        renderShot(shot, scene, source, o, 1);
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("uv_scale"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace neumip::reference
