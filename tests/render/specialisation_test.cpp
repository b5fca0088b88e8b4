// Leaving out what a scene does not need must not change the picture: the general shader (every
// module compiled in, switched by uniforms, nothing folded) and the specialised one give the
// same image for every golden shot, offset on and off, shadow factor on and off.
#include <filesystem>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "image_checks.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace neumip {
namespace {

namespace fs = std::filesystem;

TEST(Specialisation, GeneralAndSpecialisedShadersGiveTheSameImage) {
    const std::vector<Shot> shots = loadScene(fs::path(NEUMIP_SOURCE_DIR) / "tests/goldens/goldens.json");
    const Material m = loadMaterial(shots.front().material);
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(m);
    for (Shot shot : shots)
        for (bool shadow : {true, false}) {
            shot.shadow = shadow;
            SCOPED_TRACE(shot.name + (shadow ? "" : " (no shadow factor)"));
            renderer.draw(shot, {.specialise = false});
            const Image general = renderer.readback();
            renderer.draw(shot, {.specialise = true, .foldSceneConstants = true});
            const Image specialised = renderer.readback();
            ASSERT_EQ(general.pixels.size(), specialised.pixels.size());
            // Two black or two flat images would be equal as well.
            EXPECT_TRUE(testing::showsContent(general));
            EXPECT_TRUE(testing::showsContent(specialised));
            // Same formulas and weights; folding constants reorders a few float operations, so
            // values may differ in the last bits only: 1e-5 relative is ~100 ulps.
            float worst = 0.0f;
            for (size_t k = 0; k < general.pixels.size(); ++k)
                worst = std::max(worst, std::abs(general.pixels[k] - specialised.pixels[k]) /
                                            std::max(1.0f, std::abs(general.pixels[k])));
            EXPECT_LT(worst, 1e-5f);
        }
}

}  // namespace
}  // namespace neumip
