// The footprint σ of a rendered pixel and the level it reads (NEUMIP.md §3, docs/conventions.md).
// The expected level comes from the documented convention, independently of the code: the
// reference renderer filters a pixel with a Gaussian of standard deviation 0.5 pixels, so a pixel
// spanning k level-0 texels has σ = 0.5 k texels and reads level log2(σ / σ0). If the constant
// that links GL to the reference (kPixelFilterSigma) were off by a factor of two, every level
// here would be off by one.
#include <cmath>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "render/renderer.h"

namespace neumip {
namespace {

constexpr float kDocumentedPixelFilterSigma = 0.5f;  // docs/conventions.md

// Level s of the pyramid holds the value s in every texel, and an "rgb" head passes latent
// channel 0 through: the image shows the (blended) level each pixel read.
Material levelMaterial(int resolution, int levels) {
    Material m;
    m.name = "levels";
    m.baseRadius = 0.5f;
    m.pyramid.resolution = resolution;
    m.pyramid.channels = 4;
    for (int s = 0; s < levels; ++s) {
        Texture t;
        t.size = resolution >> s;
        t.channels = 4;
        t.texels.assign(size_t(t.size) * t.size * 4, float(s));
        m.pyramid.levels.push_back(std::move(t));
    }
    DenseLayer identity;
    identity.inputs = 8;
    identity.outputs = 3;
    identity.weight.assign(24, 0.0f);
    for (int o = 0; o < 3; ++o) identity.weight[o * 8 + 4] = 1.0f;  // input 4 = latent channel 0
    identity.bias.assign(3, 0.0f);
    m.decoder.layers.push_back(identity);
    m.head = Head::Rgb;
    return m;
}

TEST(Footprint, PixelReadsTheLevelOfItsGaussianFootprint) {
    constexpr int kResolution = 64, kLevels = 6, kImage = 128;
    const Material m = levelMaterial(kResolution, kLevels);
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(m, LatentPrecision::Float);
    for (float uvScale : {1.0f, 4.0f, 8.0f, 8.0f * std::sqrt(2.0f), 24.0f, 64.0f, 512.0f}) {
        Shot shot;
        shot.width = shot.height = kImage;
        shot.uvScale = glm::vec2(uvScale);
        shot.camera.type = Camera::Type::Orthographic;  // head-on: every pixel spans the same texels
        shot.camera.position = {0.0f, 3.0f, 0.0f};
        shot.camera.up = {0.0f, 0.0f, -1.0f};
        shot.camera.extent = 2.0f;  // the plane fills the image
        shot.light.direction = {0.0f, 1.0f, 0.0f};
        renderer.draw(shot);
        const Image image = renderer.readback();
        const float texelsPerPixel = uvScale * kResolution / kImage;
        const float sigma = kDocumentedPixelFilterSigma * texelsPerPixel;
        const float expected = std::clamp(std::log2(sigma / m.baseRadius), 0.0f, float(kLevels - 1));
        const float got = image.at(kImage / 2, kImage / 2, 0);
        // The blend weight is computed in float: 1e-4 is ~1000 ulps of the level, far below the
        // 1.0 step a factor of two causes.
        EXPECT_NEAR(got, expected, 1e-4f) << "uv_scale " << uvScale << ": " << texelsPerPixel << " texels per pixel";
    }
}

}  // namespace
}  // namespace neumip
