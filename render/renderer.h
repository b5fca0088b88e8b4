#pragma once
// Renders shots of a NeuMIP material into a linear float framebuffer (RGBA32F: radiance in
// RGB, coverage in alpha). Tone mapping happens only for display (present) and PNG files.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/context.h"
#include "gl/objects.h"
#include "imaging/image.h"
#include "material/material.h"
#include "meshes/mesh.h"
#include "render/gpu_material.h"
#include "render/program_key.h"
#include "render/shader_source.h"
#include "scene/scene.h"

namespace neumip {

// Image rows [top, bottom) of a shot, top row first (bottom < 0: to the last row).
struct ImageRows {
    int top = 0;
    int bottom = -1;
};

class Renderer {
public:
    explicit Renderer(gl::Context& context);
    ~Renderer();

    // Uploads the material; later draws use it. Programs stay cached across materials: their key
    // names the material (render/program_key.h), so switching back needs no compile.
    void setMaterial(const Material& material, LatentPrecision precision = LatentPrecision::Half);
    // The classic baseline instead (docs/classic.md): its maps in float textures, its own shader.
    void setMaterial(const ClassicMaterial& material);
    const Material* material() const { return material_; }

    // What decides the program of this shot with the current material; throws std::logic_error
    // before setMaterial.
    ProgramKey programKey(const Shot& shot, const ShaderOptions& options = {}) const;
    // Whether the program of this shot is compiled already (a draw of it compiles nothing).
    bool hasProgram(const Shot& shot, const ShaderOptions& options = {}) const;
    // Compiles (or takes from the cache) the program of this shot without drawing.
    void prepare(const Shot& shot, const ShaderOptions& options = {});
    // Draws one frame into the float target (resized to the shot) and waits for it: returns the
    // wall-clock milliseconds of the draw including glFinish (not the program's generation and
    // compile on a cache miss: lastDraw() has those). A zero-size shot draws nothing.
    // With `rows`, only those rows are drawn (a frame refined band by band, docs/viewer.md): the
    // other rows keep what the target held. A band that starts a new size (top 0) keeps the
    // previous image, which present() shows upscaled below the rows drawn so far; the pixels of
    // the bands equal those of one whole draw.
    double draw(const Shot& shot, const ShaderOptions& options = {}, ImageRows rows = {});

    // The parts of the last draw() or prepare(), wall clock. On a cache miss the shader source is
    // generated and compiled and linked; on llvmpipe the JIT of the shader variant then happens
    // inside the first draw, so it is part of drawMs.
    struct DrawTimes {
        bool compiled = false;   // the program was not in the cache
        double sourceMs = 0.0;   // shader source generation (0 on a hit)
        double compileMs = 0.0;  // glCompileShader + glLinkProgram of both passes (0 on a hit)
        double drawMs = 0.0;     // the draw with glFinish (what draw() returns)
        double totalMs() const { return sourceMs + compileMs + drawMs; }
    };
    const DrawTimes& lastDraw() const { return last_; }
    // The last frame: linear RGBA, top row first.
    Image readback() const;
    // Tone-maps the last frame into `framebuffer` (0: the window) at the given size; while a
    // frame is drawn band by band, the image before it under the rows not drawn yet.
    void present(GLuint framebuffer, int width, int height, float exposureStops);

    int targetWidth() const { return width_; }
    int targetHeight() const { return height_; }
    const gl::Api& api() const { return context_.api(); }

private:
    struct MeshBuffers;
    struct Programs {
        gl::Program material;  // the material pass
        gl::Program surface;   // two-pass mesh shots: the surface pass (empty for flat and forward shots)
    };
    // The cached programs of the shot; on a miss generates their sources and compiles them.
    const Programs& programs(const Shot& shot, const ShaderOptions& options);
    // Mesh shots draw in two passes: the surface pass rasterises the mesh into two float
    // targets (uv + level + irradiance, ωi.xy + ωo.xy); the material pass runs the networks once per
    // covered pixel on a full-screen triangle. Tiny triangles then cost no repeated shading.
    // The plane is shaded forward instead (shadesForward): the material pass draws the mesh.
    void drawSurfacePass(const Shot& shot, const gl::Program& program);
    void drawMaterialPass(const Shot& shot, const gl::Program& program, bool forward);
    // The camera, uv mapping and light uniforms of the mesh stages, and the mesh's draw call.
    void setSurfaceUniforms(const Shot& shot, const gl::Program& program);
    void drawMesh(const Shot& shot);
    bool backFacesHidden(const Shot& shot);
    MeshBuffers& mesh(const std::string& name);
    int flatResolution() const;
    void resizeTarget(int width, int height);

    gl::Context& context_;
    const Material* material_ = nullptr;          // one of these two is set
    const ClassicMaterial* classic_ = nullptr;
    MaterialIdentity identity_;  // of the one set, computed once by setMaterial
    DrawTimes last_;
    GpuLatents pyramid_, offset_;  // offset_: no textures without an offset module
    std::map<ProgramKey, Programs> programs_;
    std::map<std::string, std::unique_ptr<MeshBuffers>> meshes_;
    gl::VertexArray emptyVao_;
    gl::Program displayProgram_;  // made by the first present()
    // The targets, remade when the size changes (empty objects before the first draw).
    gl::Texture2D color_;
    gl::Renderbuffer depth_;
    gl::Framebuffer framebuffer_;
    std::vector<gl::Texture2D> surface_;
    gl::Framebuffer surfaceFramebuffer_;
    int width_ = 0, height_ = 0;
    // A frame drawn band by band: GL rows [bandY_, bandY_ + bandHeight_) of this draw (height
    // < 0: all), the image rows drawn so far from the top, and the image before the first band
    // (empty when that was of the same size and whole: the target itself still holds it).
    int bandY_ = 0, bandHeight_ = -1;
    int rowsDrawn_ = 0;
    gl::Texture2D previous_;
};

}  // namespace neumip
