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
};

struct ShaderSources {
    std::string vertex;    // material pass: a full-screen triangle
    std::string fragment;  // material pass: offset, pyramid, decoder
    std::string surfaceVertex;    // mesh shots only: the surface pass (frame, directions, level)
    std::string surfaceFragment;
};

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
// `channels` latents packed four per vec4 in `array`; of the decoder's direction inputs in the
// layout's order (from vec3 wi, wo); samplers prefix0.. and `function`(uv, level, out vec4
// v[arraySize]) with one textureLod per RGBA texture.
std::string guardsGlsl();
std::vector<std::string> latentInputs(const std::string& array, int channels);
std::vector<std::string> directionInputs(const DecoderLayout& layout);
std::string textureSetGlsl(const std::string& prefix, int textures, const std::string& function, const std::string& arraySize);

}  // namespace neumip
