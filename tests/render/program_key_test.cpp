// The program key (render/program_key.h) stands for the generated source: equal keys must give
// equal shader sources for every setting the generator reads, settings that do not change the
// code (the light's direction without folding, sizes, uv scale) must keep the key, and the
// renderer's cache must generate and compile only on a miss.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "render/program_key.h"
#include "render/renderer.h"

namespace neumip {
namespace {

struct Variant {
    std::string name;
    Shot shot;
};

// One base shot of each kind and one change of every setting a shot has.
std::vector<Variant> variants() {
    Shot base;
    base.width = base.height = 32;
    base.light.direction = {0.3f, 1.0f, 0.2f};
    Shot flat = base;
    flat.mode = ShotMode::Flat;
    flat.wi = {0.3f, 0.1f};
    flat.wo = {-0.2f, 0.4f};
    flat.level = 1.0f;
    std::vector<Variant> v{{"base", base}, {"flat", flat}};
    auto add = [&](const std::string& name, const Shot& from, const std::function<void(Shot&)>& change) {
        Shot s = from;
        change(s);
        v.push_back({name, s});
    };
    for (const auto& [prefix, from] : {std::pair<std::string, Shot>{"", base}, {"flat ", flat}}) {
        add(prefix + "light direction", from, [](Shot& s) { s.light.direction = {-0.5f, 1.0f, 0.1f}; });
        add(prefix + "light scaled", from, [](Shot& s) { s.light.direction *= 2.0f; });
        add(prefix + "point light", from, [](Shot& s) { s.light.type = Light::Type::Point; });
        add(prefix + "light intensity", from, [](Shot& s) { s.light.intensity = 7.0f; });
        add(prefix + "orthographic", from, [](Shot& s) { s.camera.type = Camera::Type::Orthographic; });
        add(prefix + "orthographic moved", from, [](Shot& s) {
            s.camera.type = Camera::Type::Orthographic;
            s.camera.position = {0.4f, 2.0f, 1.0f};
        });
        add(prefix + "camera moved", from, [](Shot& s) { s.camera.position = {0.4f, 2.0f, 1.0f}; });
        add(prefix + "view level", from, [](Shot& s) { s.view = ShotView::Level; });
        add(prefix + "view offset", from, [](Shot& s) { s.view = ShotView::Offset; });
        add(prefix + "view latent", from, [](Shot& s) { s.view = ShotView::Latent; });
        add(prefix + "view constant", from, [](Shot& s) { s.view = ShotView::Constant; });
        add(prefix + "latent channel 2", from, [](Shot& s) { s.latentChannel = 2; });
        add(prefix + "latent channel 99", from, [](Shot& s) { s.latentChannel = 99; });
        add(prefix + "latent channel 98", from, [](Shot& s) { s.latentChannel = 98; });  // clamps like 99
        add(prefix + "offset off", from, [](Shot& s) { s.offset = false; });
        add(prefix + "shadow off", from, [](Shot& s) { s.shadow = false; });
        add(prefix + "sphere", from, [](Shot& s) { s.mesh = "sphere"; });
        add(prefix + "size", from, [](Shot& s) { s.width = 64; });
        add(prefix + "uv scale", from, [](Shot& s) { s.uvScale = {3.0f, 2.0f}; });
        add(prefix + "exposure", from, [](Shot& s) { s.exposure = 1.0f; });
    }
    add("flat level 2.5", flat, [](Shot& s) { s.level = 2.5f; });
    add("flat level 50", flat, [](Shot& s) { s.level = 50.0f; });
    add("flat level 60", flat, [](Shot& s) { s.level = 60.0f; });  // clamps like 50
    add("flat wi", flat, [](Shot& s) { s.wi = {0.0f, -0.3f}; });
    add("flat wo", flat, [](Shot& s) { s.wo = {0.5f, 0.5f}; });
    add("flat wo -0", flat, [](Shot& s) { s.wo = {-0.0f, 0.4f}; });
    add("flat wo +0", flat, [](Shot& s) { s.wo = {0.0f, 0.4f}; });
    return v;
}

const ShaderOptions kOptions[] = {{.specialise = true, .foldSceneConstants = false},
                                  {.specialise = true, .foldSceneConstants = true},
                                  {.specialise = false, .foldSceneConstants = false},
                                  {.specialise = false, .foldSceneConstants = true},
                                  {.specialise = true, .foldSceneConstants = true, .forwardPlane = false},
                                  {.specialise = false, .foldSceneConstants = false, .forwardPlane = false}};

std::string joined(const ShaderSources& s) {
    return s.vertex + '\x1f' + s.fragment + '\x1f' + s.surfaceVertex + '\x1f' + s.surfaceFragment;
}

// Over every pair of (shot, options): equal keys give equal sources; and every pair of distinct
// sources has distinct keys (which is the same statement); count the pairs that share a source
// under different keys (allowed, a needless compile) to see the key is not far too fine.
template <typename M>
void expectKeyDecidesSource(const M& material, const std::function<ShaderSources(const Shot&, const ShaderOptions&)>& generate) {
    struct Entry {
        std::string name;
        ProgramKey key;
        std::string source;
    };
    const MaterialIdentity id = identifyMaterial(material);
    std::vector<Entry> entries;
    for (const Variant& v : variants())
        for (size_t o = 0; o < std::size(kOptions); ++o)
            entries.push_back({v.name + " / options " + std::to_string(o), programKey(id, v.shot, kOptions[o]),
                               joined(generate(v.shot, kOptions[o]))});
    int sameSourceOtherKey = 0, pairs = 0;
    for (size_t a = 0; a < entries.size(); ++a)
        for (size_t b = a + 1; b < entries.size(); ++b) {
            const bool sameKey = entries[a].key == entries[b].key, sameSource = entries[a].source == entries[b].source;
            if (sameKey) EXPECT_TRUE(sameSource) << entries[a].name << " and " << entries[b].name << ": one key, two sources";
            if (sameSource && !sameKey) ++sameSourceOtherKey;
            ++pairs;
        }
    // Only the raw-direction fold (a scaled light) and the like: a few percent of all pairs at most.
    EXPECT_LT(sameSourceOtherKey, pairs / 20);
}

TEST(ProgramKey, EqualKeysGiveEqualNeuMipSources) {
    for (bool offset : {true, false}) {
        SCOPED_TRACE(offset ? "with offset" : "without offset");
        const Material m = makeTestMaterial({.resolution = 16, .levels = 4, .offset = offset});
        expectKeyDecidesSource(m, [&](const Shot& s, const ShaderOptions& o) { return generateShaders(m, s, o); });
    }
}

TEST(ProgramKey, EqualKeysGiveEqualClassicSources) {
    ClassicMaterial c;
    c.name = "classic";
    c.depth = 0.1f;
    Texture level0;
    level0.size = 16;
    level0.channels = kClassicChannels;
    level0.texels.assign(size_t(16) * 16 * kClassicChannels, 0.5f);
    c.maps = buildMipChain(level0, 4);
    expectKeyDecidesSource(c, [&](const Shot& s, const ShaderOptions& o) { return generateClassicShaders(c, s, o); });
}

TEST(ProgramKey, SettingsThatChangeNoCodeKeepTheKey) {
    const MaterialIdentity id = identifyMaterial(makeTestMaterial({.resolution = 16, .levels = 4}));
    const std::vector<Variant> v = variants();
    auto key = [&](const std::string& name, const ShaderOptions& o = {}) {
        for (const Variant& x : v)
            if (x.name == name) return programKey(id, x.shot, o);
        ADD_FAILURE() << "no variant " << name;
        return ProgramKey{};
    };
    // What the viewer changes every frame without folding: the light, the camera, sizes.
    for (const char* name : {"light direction", "light intensity", "camera moved", "size", "uv scale", "exposure"})
        EXPECT_EQ(key(name), key("base")) << name;
    EXPECT_NE(key("light direction", {.foldSceneConstants = true}), key("base", {.foldSceneConstants = true}));
    EXPECT_NE(key("point light"), key("base"));
    EXPECT_NE(key("offset off"), key("base"));
    EXPECT_EQ(key("offset off", {.specialise = false}), key("base", {.specialise = false}));  // a uniform
}

TEST(ProgramKey, MaterialIdentityFollowsTheCodeNotTheTexels) {
    const Material a = makeTestMaterial({.resolution = 16, .levels = 4});
    Material texels = a, weights = a, minCos = a;
    texels.pyramid.levels[0].texels[3] += 1.0f;
    weights.decoder.layers[1].weight[5] += 1e-6f;
    minCos.offset->minCos = 0.5f;
    EXPECT_EQ(identifyMaterial(a), identifyMaterial(texels));
    EXPECT_NE(identifyMaterial(a).hash, identifyMaterial(weights).hash);
    EXPECT_NE(identifyMaterial(a).hash, identifyMaterial(minCos).hash);
    EXPECT_NE(identifyMaterial(a).hash, identifyMaterial(makeTestMaterial({.resolution = 16, .levels = 4, .seed = 2})).hash);
    // The light reads' scales are in the code, in their order (the weights are the same).
    TestMaterialOptions o{.resolution = 16, .levels = 4};
    o.decoderLayout.lightRead = LightRead{{0.25f, 0.5f}, 0.2f};
    const Material reads = makeTestMaterial(o);
    Material swapped = reads;
    swapped.decoderLayout.lightRead->scales = {0.5f, 0.25f};
    EXPECT_NE(identifyMaterial(reads).hash, identifyMaterial(swapped).hash);
}

TEST(ProgramKey, RendererCompilesOnlyOnAMiss) {
    const Material a = testing::loadedTestMaterial({.resolution = 16, .levels = 4}, "key-a");
    const Material b = testing::loadedTestMaterial({.resolution = 16, .levels = 4, .seed = 3}, "key-b");
    Renderer renderer(testing::osmesaContext());
    renderer.setMaterial(a);
    Shot shot;
    shot.width = shot.height = 16;
    EXPECT_FALSE(renderer.hasProgram(shot));
    renderer.draw(shot);
    EXPECT_TRUE(renderer.lastDraw().compiled);
    EXPECT_GT(renderer.lastDraw().compileMs, 0.0);
    EXPECT_TRUE(renderer.hasProgram(shot));
    const Image first = renderer.readback();
    shot.light.direction = {-0.4f, 1.0f, 0.3f};  // a uniform without folding
    renderer.draw(shot);
    EXPECT_FALSE(renderer.lastDraw().compiled);
    EXPECT_EQ(renderer.lastDraw().sourceMs, 0.0);
    renderer.setMaterial(b);
    EXPECT_FALSE(renderer.hasProgram(shot));
    renderer.draw(shot);
    EXPECT_TRUE(renderer.lastDraw().compiled);
    renderer.setMaterial(a);  // back: still cached
    EXPECT_TRUE(renderer.hasProgram(shot));
    shot.light.direction = Shot{}.light.direction;
    renderer.draw(shot);
    EXPECT_FALSE(renderer.lastDraw().compiled);
    EXPECT_EQ(renderer.readback().pixels, first.pixels);
}

}  // namespace
}  // namespace neumip
