#pragma once
// What a source looks like from straight above, per texel: the first surface a vertical ray
// meets. These are the trainer's optional starting latents (`neumip-train --init-features`,
// docs/training.md "Latents started from the mesostructure"): a latent pyramid that starts
// from height, normal, albedo and visibility needs far fewer steps to become useful than one
// that starts from noise.
#include <array>
#include <cstdint>

#include "material/material.h"
#include "reference/source.h"

namespace neumip::reference {

struct SurfaceFeatureOptions {
    int resolution = 256;      // texels per period
    int samplesPerAxis = 4;    // stratified sub-texel positions per axis (box-filtered texel)
    int visibilityRays = 16;   // cosine-weighted rays per sub-texel position for `visibility`
    int threads = 2;
    uint64_t seed = 1;
};

// Channel c of the texture is kSurfaceFeatureNames[c].
//   height      1 + z/H of the hit (1 on the top plane, 0 at the deepest point; 0 where nothing is hit)
//   normal_x/y  the hit's outward normal in the local frame
//   albedo_r/g/b the diffuse reflectance ρ there
//   visibility  the fraction of cosine-weighted directions around the normal that escape the patch
inline constexpr std::array<const char*, 7> kSurfaceFeatureNames = {
    "height", "normal_x", "normal_y", "albedo_r", "albedo_g", "albedo_b", "visibility"};

// Texel-major, rows v-up (docs/conventions.md), every texel the mean over its sub-texel samples.
Texture surfaceFeatures(const MaterialSource& source, const SurfaceFeatureOptions& options);

}  // namespace neumip::reference
