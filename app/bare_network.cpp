#include "app/bare_network.h"

#include <chrono>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gl/state.h"
#include "render/shader_source.h"

namespace neumip {
namespace {

// wi comes from a uniform and wo varies over the image, so that nothing folds at compile time.
std::string fragmentSource(const Material& m, BareProbe probe) {
    const int textures = layout::rgbaTextures(m.pyramid.channels);
    std::string f = "#version 330 core\nuniform vec3 uWi;\nuniform float uLevel;\nin vec2 vScreen;\nout vec4 fragColor;\n";
    f += guardsGlsl();  // halfVector, for a decoder that reads it
    f += textureSetGlsl("uPyramid", textures, "samplePyramid", std::to_string(textures));
    std::string body = "    vec2 uv = 4.0 * vScreen;\n"
                       "    vec3 wo = normalize(vec3(vScreen - 0.5, 1.0));\n";
    if (probe == BareProbe::AllDiscarded) body += "    if (gl_FragCoord.x >= 0.0) discard;\n";
    if (m.offset) {
        const int offsetTextures = layout::rgbaTextures(m.offset->texture.channels);
        f += textureSetGlsl("uOffset", offsetTextures, "sampleOffsetTexture", std::to_string(offsetTextures));
        std::vector<std::string> in = latentInputs("t", m.offset->texture.channels);
        in.push_back("wo.x");
        in.push_back("wo.y");
        f += generateNetwork(m.offset->network, fmt::format("float offsetNetwork(vec4 t[{}], vec3 wo)", offsetTextures), in,
                             {"float r ="}, "    return r;\n");
        body += fmt::format("    vec4 t[{}];\n    sampleOffsetTexture(uv, uLevel, t);\n", offsetTextures);
        const char* shift = "uv += offsetNetwork(t, wo) * wo.xy / max(wo.z, 0.6);";
        body += probe == BareProbe::OffsetUnderUntakenBranch ? fmt::format("    if (gl_FragCoord.x < 0.0) {}\n", shift)
                                                             : fmt::format("    {}\n", shift);
    }
    std::vector<std::string> in = directionInputs(m.decoderLayout);
    // A light read's inputs take the same latents: the probe times the network, not the second fetch.
    for (int read = 0; read < m.decoderLayout.latentReads(); ++read)
        for (const std::string& name : latentInputs("v", m.pyramid.channels)) in.push_back(name);
    std::vector<std::string> outputs;
    for (int k = 0; k < m.decoder.outputs(); ++k) outputs.push_back(fmt::format("y[{}] =", k));
    f += generateNetwork(m.decoder,
                         fmt::format("void decoderNetwork(vec3 wi, vec3 wo, vec4 v[{}], out float y[{}])", textures, m.decoder.outputs()),
                         in, outputs);
    body += fmt::format("    vec4 v[{}];\n    samplePyramid(uv, uLevel, v);\n", textures);
    body += fmt::format("    float y[{}];\n    decoderNetwork(uWi, wo, v, y);\n", m.decoder.outputs());
    body += "    fragColor = vec4(y[0], y[1], y[2], 1.0);\n";
    return f + "void main() {\n" + body + "}\n";
}

const char* kVertex = R"(#version 330 core
out vec2 vScreen;
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vScreen = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

}  // namespace

BareNetworkPass::BareNetworkPass(const gl::Api& gl, const Material& material, LatentPrecision precision, BareProbe probe)
    : gl_(gl), program_(gl, kVertex, fragmentSource(material, probe)), pyramid_(uploadLatents(gl, material.pyramid, precision)),
      vao_(gl) {
    if (material.offset) offset_ = uploadLatents(gl, material.offset->texture, precision);
}

double BareNetworkPass::draw(int size) {
    if (size != size_) {
        color_ = gl::Texture2D(gl_);
        color_.allocate(GL_RGBA32F, size, size, 1);
        color_.setSampling(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
        framebuffer_ = gl::Framebuffer(gl_);
        framebuffer_.attachColor(color_);
        framebuffer_.requireComplete();
        size_ = size;
    }
    const auto start = std::chrono::steady_clock::now();
    gl::DrawState state;
    state.framebuffer = framebuffer_.id();
    state.viewportWidth = state.viewportHeight = size;
    state.depthTest = false;
    state.depthWrite = false;
    state.clearDepth = false;
    gl::applyDrawState(gl_, state);
    gl_.UseProgram(program_.id());
    GLint unit = 0;
    auto bind = [&](const gl::Texture2D& texture, const std::string& name) {
        gl_.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl_.BindTexture(GL_TEXTURE_2D, texture.id());
        gl_.Uniform1i(program_.uniform(name.c_str()), unit++);
    };
    for (size_t k = 0; k < pyramid_.textures.size(); ++k) bind(pyramid_.textures[k], fmt::format("uPyramid{}", k));
    for (size_t k = 0; k < offset_.textures.size(); ++k) bind(offset_.textures[k], fmt::format("uOffset{}", k));
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.Uniform3f(program_.uniform("uWi"), 0.3f, 0.2f, 0.93f);
    gl_.Uniform1f(program_.uniform("uLevel"), 0.5f);  // between two levels: trilinear like the renderer
    gl_.BindVertexArray(vao_.id());
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    gl_.BindVertexArray(0);
    gl_.Finish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace neumip
