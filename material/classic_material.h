#pragma once
// The classic non-neural baseline of the report (docs/classic.md): the maps a real-time renderer
// would use without a neural material, baked from the same material source as the references
// (reference/classic_bake.h) and shaded by parallax occlusion mapping with the source's BRDF
// (glsl/classic.frag). Nothing here is learned.
#include <string>

#include "material/material.h"

namespace neumip {

// Channels of ClassicMaterial::maps, texel by texel, in three RGBA textures.
enum ClassicChannel {
    kClassicAlbedo = 0,      // ρ, 3 channels
    kClassicHeight = 3,      // h in [0, 1]: 1 on the top plane z = 0, 0 at z = -H
    kClassicNormal = 4,      // mesostructure normal in the local frame, 3 channels (unit at level 0)
    kClassicSpecular = 7,    // ks, weight of the GGX lobe
    kClassicF0 = 8,          // Schlick reflectance at normal incidence, 3 channels
    kClassicRoughness = 11,  // GGX α
    kClassicChannels = 12
};

struct ClassicMaterial {
    std::string name;
    float depth = 0.0f;       // H in periods: the relief spans -H <= z <= 0 (NEUMIP.md §2)
    float baseRadius = 0.5f;  // σ0 of level 0 in texels: the level formula of the NeuMIP shaders
    LatentPyramid maps;       // kClassicChannels channels, level s = 2x2 box mean of level s - 1
};

// Checks shapes and values; throws MaterialError naming `where` and what is wrong.
void validateClassicMaterial(const ClassicMaterial& material, const std::string& where);

}  // namespace neumip
