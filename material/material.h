#pragma once
// A NeuMIP material in memory: the format of NEUMIP.md §6. Loading validates everything and
// throws MaterialError with a message naming the file and the field.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "material/layout.h"

namespace neumip {

// Version 2 adds decoder.inputs and decoder.cosine_factored; version 1 files mean
// ["wi", "wo"] and false, and still load. Version 3 adds offset.steps; older files mean 1.
// Version 4 adds the optional decoder.light_read (one scale); older files have none. Version 5
// gives the light read a list of scales. Version 6 adds the optional offset.march.
inline constexpr int kMaterialVersion = 6;
inline constexpr int kMaxOffsetSteps = 8;
inline constexpr int kMaxMarchSamples = 32;

struct MaterialError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One level of a latent texture. Rows are v-up: row j is centred at v = (j + 0.5) / size, the
// order glTexImage2D expects (docs/conventions.md).
struct Texture {
    int size = 0;      // texels per period, both axes
    int channels = 0;
    std::vector<float> texels;  // size * size * channels, channel-interleaved
    float at(int i, int j, int c) const { return texels[(size_t(j) * size + i) * channels + c]; }
    float& at(int i, int j, int c) { return texels[(size_t(j) * size + i) * channels + c]; }
};

// T_0 ... T_{L-1}: level s has resolution >> s texels per period, each level its own data.
struct LatentPyramid {
    int resolution = 0;
    int channels = 0;
    std::vector<Texture> levels;
    int levelCount() const { return int(levels.size()); }
};

// Fully connected layer, weight row-major [out][in] like a PyTorch Linear.
struct DenseLayer {
    int inputs = 0;
    int outputs = 0;
    std::vector<float> weight;
    std::vector<float> bias;
    float w(int o, int i) const { return weight[size_t(o) * inputs + i]; }
};

// ReLU between layers, none after the last.
struct Mlp {
    std::vector<DenseLayer> layers;
    int inputs() const { return layers.empty() ? 0 : layers.front().inputs; }
    int outputs() const { return layers.empty() ? 0 : layers.back().outputs; }
    int multiplyAdds() const;
};

struct OffsetModule {
    LatentPyramid texture;   // level 0 trained, coarser levels by buildMipChain
    float minCos = 0.6f;     // the 0.6 of H: u' = u + r (ωo.x, ωo.y) / max(ωo.z, min_cos)
    Mlp network;             // [T_off(u), ωo.x, ωo.y] -> r
    // Fixed-point steps of u' = u + r(T_off(u')) d: u_0 = u, u_{k+1} = u + r(T_off(u_k), ωo) d
    // with d = (ωo.x, ωo.y) / max(ωo.z, min_cos). 1 is the paper's single step; more let the
    // depth be read where the ray lands, as parallax occlusion mapping refines its hit.
    int steps = 1;
    // With a march (docs/conventions.md, "The offset march") the network's output is a surface
    // depth s = depth · sigmoid(F_off) in (0, depth), and u' is where the view ray first passes
    // below it, found as parallax occlusion mapping finds its hit: `samples` equal steps in depth
    // down to `depth`, then the secant of the bracketing pair. Needs steps = 1.
    struct March {
        int samples = 8;
        float depth = 0.1f;  // periods of uv per unit of the ray's depth, as r
    };
    std::optional<March> march;
};

struct Material {
    std::string name;
    std::string description;
    float baseRadius = 0.5f;  // σ0 in level-0 texels
    LatentPyramid pyramid;
    std::optional<OffsetModule> offset;
    Mlp decoder;              // [directions of decoderLayout, v_0 .. v_{c-1}, light read's v_0 .. v_{c-1}] -> head inputs
    DecoderLayout decoderLayout;
    Head head = Head::YuvExpShadow;
    nlohmann::json training;  // provenance, null when absent
    std::filesystem::path folder;  // where it was loaded from (empty if built in memory)
};

Material loadMaterial(const std::filesystem::path& folder);
// Writes material.json, pyramid.exr and (if present) offset.exr; EXR levels past the material's
// are filled with 2x2 box downsamples. `half` stores half floats.
void saveMaterial(const Material& material, const std::filesystem::path& folder, bool half = true);
// Checks shapes and values of an in-memory material (what loadMaterial checks after parsing).
void validateMaterial(const Material& material, const std::string& where);

// levels[0] given; level s+1 = 2x2 box average of level s, down to `levels` levels.
LatentPyramid buildMipChain(const Texture& level0, int levels);

}  // namespace neumip
