#pragma once
// A material's latent textures on the GPU: each pyramid level is one level of a GL mip chain
// (independent data per level, GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT), four channels per texture.
#include <vector>

#include "gl/objects.h"
#include "material/material.h"

namespace neumip {

enum class LatentPrecision { Half, Float };  // GL_RGBA16F or GL_RGBA32F

struct GpuLatents {
    std::vector<gl::Texture2D> textures;  // ceil(channels / 4)
};

GpuLatents uploadLatents(const gl::Api& gl, const LatentPyramid& pyramid, LatentPrecision precision);

}  // namespace neumip
