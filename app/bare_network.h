#pragma once
// The bench's floor for a material's networks: one full-screen pass doing only the arithmetic
// the model needs per pixel (offset fetch and network, pyramid fetch, decoder, weights baked as
// literals), with no frame, no level computation, no guards and no surface pass. The renderer's
// frame costs this plus what it adds; neumip-bench prints both in one interleaved run.
#include "gl/objects.h"
#include "material/material.h"
#include "render/gpu_material.h"

namespace neumip {

// Probes of llvmpipe's control flow: whether code no pixel of a block runs is skipped.
enum class BareProbe {
    None,
    OffsetUnderUntakenBranch,  // the offset inside an if that no pixel takes
    AllDiscarded,              // every pixel discarded before the networks
};

class BareNetworkPass {
public:
    BareNetworkPass(const gl::Api& gl, const Material& material, LatentPrecision precision, BareProbe probe = BareProbe::None);
    // Draws a size x size image (every pixel covered) and waits for it: wall-clock ms.
    double draw(int size);

private:
    const gl::Api& gl_;
    gl::Program program_;
    GpuLatents pyramid_, offset_;
    gl::VertexArray vao_;
    gl::Texture2D color_;
    gl::Framebuffer framebuffer_;
    int size_ = 0;
};

}  // namespace neumip
