#pragma once
// What decides the generated program of a shot (render/shader_source.cpp): the material's
// identity, the shot's settings that become code, and the shader options. Equal keys give equal
// shader sources, so the renderer's program cache is keyed by it and generates the source only
// on a miss; the viewer asks the renderer with it whether a change needs a compile.
//
// The key mirrors what generateShaders / generateClassicShaders read: a setting that the
// generator starts to read must be added here (tests/render/program_key_test.cpp checks that
// equal keys give equal sources over a set of shots that vary every setting).
#include <array>
#include <compare>
#include <cstdint>

#include "material/classic_material.h"
#include "material/material.h"
#include "render/shader_source.h"
#include "scene/scene.h"

namespace neumip {

// A material as the generator sees it, computed once when the material is set: a hash of
// everything the generated code contains (sizes, networks, constants; not the texels, which are
// textures) and the few sizes the shot settings are clamped to.
struct MaterialIdentity {
    std::uint64_t hash = 0;
    bool classic = false;  // the classic baseline (generateClassicShaders)
    int channels = 0;      // latent channels
    int levels = 0;        // pyramid levels
    bool hasOffset = false;
    auto operator<=>(const MaterialIdentity&) const = default;
};

MaterialIdentity identifyMaterial(const Material& material);
MaterialIdentity identifyMaterial(const ClassicMaterial& material);

struct ProgramKey {
    MaterialIdentity material;
    bool specialise = true;
    bool flat = false;
    bool forward = false;  // one pass over the mesh (shadesForward) instead of two
    bool orthographic = false;
    bool pointLight = false;
    ShotView view = ShotView::Radiance;
    int latentChannel = 0;  // clamped to the material's channels (NeuMIP only)
    bool offset = false;    // the offset module is compiled in
    bool shadow = false;    // specialised: the shadow factor's constant; general: a uniform (false)
    bool planeFrame = false;  // scene constants folded on the plane
    // Bit patterns of the floats that become literals (0 where the shot does not fold them):
    // the folded light and view directions, and a flat shot's clamped level, ωi.xy and ωo.xy.
    std::array<std::uint32_t, 3> constWi{}, constWo{};
    std::array<std::uint32_t, 5> flatConstants{};
    auto operator<=>(const ProgramKey&) const = default;
};

ProgramKey programKey(const MaterialIdentity& material, const Shot& shot, const ShaderOptions& options);

}  // namespace neumip
