#pragma once
// Trilinear lookup in a latent pyramid with GL_REPEAT semantics, texel centres at (i + 0.5) / N
// (NEUMIP.md §3): what GL_LINEAR_MIPMAP_LINEAR does in glsl/pyramid.glsl.
#include <glm/glm.hpp>

#include "material/material.h"

namespace neumip {

// Bilinear lookup of one level with wrap-around; writes texture.channels values.
void sampleBilinear(const Texture& texture, glm::vec2 uv, float* out);
// (1 - t) T_floor(l) + t T_ceil(l) with l clamped to [0, L - 1].
void samplePyramid(const LatentPyramid& pyramid, glm::vec2 uv, float level, float* out);

}  // namespace neumip
