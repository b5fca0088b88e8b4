#include "render/program_key.h"

#include <algorithm>
#include <bit>
#include <string_view>

#include <glm/glm.hpp>

namespace neumip {
namespace {

// 64-bit FNV-1a over the bytes fed to it.
class Hasher {
public:
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t k = 0; k < n; ++k) hash_ = (hash_ ^ p[k]) * 0x100000001b3ull;
    }
    void add(int v) { bytes(&v, sizeof v); }
    void add(float v) { add(int(std::bit_cast<std::uint32_t>(v))); }
    void add(const std::vector<float>& v) {
        add(int(v.size()));
        bytes(v.data(), v.size() * sizeof(float));
    }
    void add(std::string_view tag) { bytes(tag.data(), tag.size()); }
    void add(const Mlp& mlp) {
        add(int(mlp.layers.size()));
        for (const DenseLayer& l : mlp.layers) {
            add(l.inputs);
            add(l.outputs);
            add(l.weight);
            add(l.bias);
        }
    }
    void add(const LatentPyramid& p) {  // the sizes only: the texels are textures, not code
        add(p.resolution);
        add(p.levelCount());
        add(p.channels);
    }
    std::uint64_t value() const { return hash_; }

private:
    std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }
std::array<std::uint32_t, 3> bits(glm::vec3 v) { return {bits(v.x), bits(v.y), bits(v.z)}; }

}  // namespace

MaterialIdentity identifyMaterial(const Material& m) {
    Hasher h;
    h.add("neumip");
    h.add(m.baseRadius);
    h.add(m.pyramid);
    h.add(int(m.head));
    h.add(int(m.decoderLayout.directions.size()));
    for (DirectionInput d : m.decoderLayout.directions) h.add(int(d));
    h.add(int(m.decoderLayout.cosineFactored));
    h.add(int(m.decoderLayout.lightRead.has_value()));
    if (const auto& light = m.decoderLayout.lightRead) {
        h.add(int(light->scales.size()));
        for (float scale : light->scales) h.add(scale);
        h.add(light->minCos);
    }
    h.add(m.decoder);
    h.add(int(m.offset.has_value()));
    if (m.offset) {
        h.add(m.offset->texture);
        h.add(m.offset->minCos);
        h.add(m.offset->steps);
        h.add(int(m.offset->march.has_value()));
        if (const auto& march = m.offset->march) {
            h.add(march->samples);
            h.add(march->depth);
        }
        h.add(m.offset->network);
    }
    return {h.value(), false, m.pyramid.channels, m.pyramid.levelCount(), m.offset.has_value()};
}

MaterialIdentity identifyMaterial(const ClassicMaterial& m) {
    Hasher h;
    h.add("classic");
    h.add(m.baseRadius);
    h.add(m.depth);
    h.add(m.maps);
    return {h.value(), true, m.maps.channels, m.maps.levelCount(), false};
}

ProgramKey programKey(const MaterialIdentity& material, const Shot& shot, const ShaderOptions& options) {
    ProgramKey k;
    k.material = material;
    k.specialise = options.specialise;
    k.flat = shot.mode == ShotMode::Flat;
    k.forward = shadesForward(shot, options);
    k.orthographic = shot.camera.type == Camera::Type::Orthographic;
    k.pointLight = shot.light.type == Light::Type::Point;
    k.view = shot.view;
    // The general shader switches the shadow factor and the offset module by uniforms.
    k.shadow = options.specialise && shot.shadow;
    if (!material.classic) {
        k.latentChannel = std::min(shot.latentChannel, material.channels - 1);
        k.offset = material.hasOffset && (shot.offset || !options.specialise);
    }
    k.planeFrame = options.specialise && options.foldSceneConstants && !k.flat && shot.mesh == "plane";
    // Raw (not normalised) directions: equal raw values give equal literals; the reverse need not
    // hold, which costs at most a compile.
    if (k.planeFrame && !k.pointLight) k.constWi = bits(shot.light.direction);
    if (k.planeFrame && k.orthographic) k.constWo = bits(shot.camera.target - shot.camera.position);
    if (k.flat)
        k.flatConstants = {bits(std::clamp(shot.level, 0.0f, float(material.levels - 1))), bits(shot.wi.x), bits(shot.wi.y),
                           bits(shot.wo.x), bits(shot.wo.y)};
    return k;
}

}  // namespace neumip
