#include "render/gpu_material.h"

namespace neumip {

GpuLatents uploadLatents(const gl::Api& gl, const LatentPyramid& p, LatentPrecision precision) {
    GpuLatents out;
    const int textures = layout::rgbaTextures(p.channels);
    for (int k = 0; k < textures; ++k) {
        gl::Texture2D t(gl);
        t.allocate(precision == LatentPrecision::Half ? GL_RGBA16F : GL_RGBA32F, p.resolution, p.resolution, p.levelCount());
        for (int s = 0; s < p.levelCount(); ++s) {
            const Texture& level = p.levels[s];
            // Channels 4k .. 4k+3 of this level (4 = layout::kChannelsPerTexture, one RGBA texel);
            // missing channels (c not a multiple of 4) are 0.
            std::vector<float> rgba(size_t(level.size) * level.size * 4, 0.0f);
            for (size_t texel = 0; texel < size_t(level.size) * level.size; ++texel)
                for (int c = 0; c < 4 && 4 * k + c < p.channels; ++c)
                    rgba[texel * 4 + c] = level.texels[texel * p.channels + 4 * k + c];
            t.upload(s, level.size, level.size, GL_RGBA, rgba.data());
        }
        t.setSampling(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT);
        out.textures.push_back(std::move(t));
    }
    return out;
}

}  // namespace neumip
