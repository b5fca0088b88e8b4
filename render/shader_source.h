#pragma once
// Generates the fragment shader of a material for one scene. Weights are baked into the source
// as literals: on llvmpipe that ran ~10x faster than a uniform block and compiled ~100x faster.
// What the scene does not need is left out (docs/rendering.md, "Specialisation").
#include <string>
#include <vector>

#include "material/classic_material.h"
#include "material/material.h"
#include "scene/scene.h"

namespace neumip {

struct ShaderOptions {
    // false: the general shader: every module compiled in and switched by uniforms (offset,
    // shadow factor), nothing folded. The images must equal the specialised ones.
    bool specialise = true;
    // Also bake what the scene fixes per shot into the code: on the plane the frame, and with a
    // directional light ωi, with an orthographic camera ωo, so the compiler folds their terms
    // of the first layers. The shader then changes with the light, so interactive use (the
    // viewer) leaves it off; captures, benchmarks and the report turn it on.
    bool foldSceneConstants = false;
    // Shade the plane forward, in one pass (shadesForward); false: two passes like every other
    // mesh. The images are the same bits either way (tests/render/passes_test.cpp).
    bool forwardPlane = true;
};

struct ShaderSources {
    std::string vertex;    // material pass: a full-screen triangle, or the mesh (forward)
    std::string fragment;  // material pass: offset, pyramid, decoder
    std::string surfaceVertex;    // mesh shots in two passes only: the surface pass (frame, directions, level)
    std::string surfaceFragment;
};

// Whether a shot is shaded forward, in one pass over the mesh, instead of a surface pass into
// float targets and a full-screen material pass. The plane: its two triangles cover whole 4x4
// blocks, so the one pass wastes no lanes and saves the targets' writes and reads
// (docs/rendering.md). Meshes of small triangles (the sphere) keep two passes, which shade each
// pixel once however small its triangles.
bool shadesForward(const Shot& shot, const ShaderOptions& options);

// GLSL for `shot` rendering `material`; the result depends only on what changes the code
// (mode, mesh vs flat, light and camera type, view, enabled modules, weights), so it is also
// the key of the program cache.
ShaderSources generateShaders(const Material& material, const Shot& shot, const ShaderOptions& options = {});

// Parallax occlusion mapping steps of the classic baseline: 8 head-on, 64 at grazing angles.
inline constexpr int kClassicMinSteps = 8, kClassicMaxSteps = 64;

// GLSL of the classic baseline (glsl/classic.frag) for `shot`; the same surface pass and level
// formula as generateShaders, so both see the same uv, level and directions.
ShaderSources generateClassicShaders(const ClassicMaterial& material, const Shot& shot, const ShaderOptions& options = {});

// Straight-line GLSL for one network: `signature` is the function head, `inputs` the GLSL
// expressions of its inputs in order, `outputs` the assignment heads ("y[0] =", "float r =")
// of its outputs, `epilogue` the statements after them.
std::string generateNetwork(const Mlp& mlp, const std::string& signature, const std::vector<std::string>& inputs,
                            const std::vector<std::string>& outputs, const std::string& epilogue = "");

// A float literal GLSL reads back to the same float.
std::string glslFloat(float value);

// Pieces the generators build with, for other GLSL that must read the model the same way (the
// bench's bare network pass): the model's constants and glsl/guards.glsl; the GLSL expressions of
// `channels` latents packed four per vec4 in `array`, from its element `firstTexture` on; of the decoder's direction inputs in the
// layout's order (from vec3 wi, wo); samplers prefix0.. and `function`(uv, level, out vec4
// v[arraySize]) with one textureLod per RGBA texture.
std::string guardsGlsl();
std::vector<std::string> latentInputs(const std::string& array, int channels, int firstTexture = 0);
std::vector<std::string> directionInputs(const DecoderLayout& layout);
std::string textureSetGlsl(const std::string& prefix, int textures, const std::string& function, const std::string& arraySize);

}  // namespace neumip
