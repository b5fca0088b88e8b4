#pragma once
// Renders shots of a NeuMIP material into a linear float framebuffer (RGBA32F: radiance in
// RGB, coverage in alpha). Tone mapping happens only for display (present) and PNG files.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/context.h"
#include "gl/objects.h"
#include "imaging/image.h"
#include "material/material.h"
#include "meshes/mesh.h"
#include "render/gpu_material.h"
#include "render/shader_source.h"
#include "scene/scene.h"

namespace neumip {

class Renderer {
public:
    explicit Renderer(gl::Context& context);
    ~Renderer();

    // Uploads the material; later draws use it. Cached programs of other materials are dropped.
    void setMaterial(const Material& material, LatentPrecision precision = LatentPrecision::Half);
    // The classic baseline instead (docs/classic.md): its maps in float textures, its own shader.
    void setMaterial(const ClassicMaterial& material);
    const Material* material() const { return material_; }

    // Compiles (or takes from the cache) the program of this shot without drawing.
    void prepare(const Shot& shot, const ShaderOptions& options = {});
    // Draws one frame into the float target (resized to the shot) and waits for it: returns the
    // wall-clock milliseconds of the draw including glFinish. A zero-size shot draws nothing.
    double draw(const Shot& shot, const ShaderOptions& options = {});
    // The last frame: linear RGBA, top row first.
    Image readback() const;
    // Tone-maps the last frame into `framebuffer` (0: the window) at the given size.
    void present(GLuint framebuffer, int width, int height, float exposureStops);

    int targetWidth() const { return width_; }
    int targetHeight() const { return height_; }
    const gl::Api& api() const { return context_.api(); }

private:
    struct MeshBuffers;
    const gl::Program& program(const std::string& vertex, const std::string& fragment);
    // Mesh shots draw in two passes: the surface pass rasterises the mesh into two float
    // targets (uv + level + irradiance, ωi.xy + ωo.xy); the material pass runs the networks once per
    // covered pixel on a full-screen triangle. Tiny triangles then cost no repeated shading.
    void drawSurfacePass(const Shot& shot, const gl::Program& program);
    void drawMaterialPass(const Shot& shot, const gl::Program& program);
    MeshBuffers& mesh(const std::string& name);
    ShaderSources shaders(const Shot& shot, const ShaderOptions& options) const;
    int flatResolution() const;
    void resizeTarget(int width, int height);

    gl::Context& context_;
    const Material* material_ = nullptr;          // one of these two is set
    const ClassicMaterial* classic_ = nullptr;
    std::optional<GpuLatents> pyramid_, offset_;
    std::map<std::string, gl::Program> programs_;
    std::map<std::string, std::unique_ptr<MeshBuffers>> meshes_;
    gl::VertexArray emptyVao_;
    std::optional<gl::Program> displayProgram_;
    std::optional<gl::Texture2D> color_;
    std::optional<gl::Renderbuffer> depth_;
    std::optional<gl::Framebuffer> framebuffer_;
    std::vector<gl::Texture2D> surface_;
    std::optional<gl::Framebuffer> surfaceFramebuffer_;
    int width_ = 0, height_ = 0;
};

}  // namespace neumip
