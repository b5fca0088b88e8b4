#include "render/renderer.h"

#include <chrono>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include "glsl_sources.h"
#include "gl/state.h"

namespace neumip {

struct Renderer::MeshBuffers {
    gl::Buffer vertices;
    gl::Buffer indices;
    gl::VertexArray vao;
    GLsizei count = 0;
    explicit MeshBuffers(const gl::Api& gl) : vertices(gl), indices(gl), vao(gl) {}
};

Renderer::Renderer(gl::Context& context) : context_(context), emptyVao_(context.api()) {}
Renderer::~Renderer() = default;

void Renderer::setMaterial(const Material& material, LatentPrecision precision) {
    material_ = &material;
    classic_ = nullptr;
    programs_.clear();
    pyramid_ = uploadLatents(api(), material.pyramid, precision);
    offset_.reset();
    if (material.offset) offset_ = uploadLatents(api(), material.offset->texture, precision);
}

void Renderer::setMaterial(const ClassicMaterial& material) {
    validateClassicMaterial(material, "classic material '" + material.name + "'");
    material_ = nullptr;
    classic_ = &material;
    programs_.clear();
    pyramid_ = uploadLatents(api(), material.maps, LatentPrecision::Float);
    offset_.reset();
}

ShaderSources Renderer::shaders(const Shot& shot, const ShaderOptions& options) const {
    if (classic_) return generateClassicShaders(*classic_, shot, options);
    if (!material_) throw std::logic_error("Renderer: draw or prepare before setMaterial");
    return generateShaders(*material_, shot, options);
}

int Renderer::flatResolution() const { return classic_ ? classic_->maps.resolution : material_->pyramid.resolution; }

const gl::Program& Renderer::program(const std::string& vertex, const std::string& fragment) {
    const std::string key = vertex + '\x1f' + fragment;
    auto it = programs_.find(key);
    if (it == programs_.end()) it = programs_.emplace(key, gl::Program(api(), vertex, fragment)).first;
    return it->second;
}

Renderer::MeshBuffers& Renderer::mesh(const std::string& name) {
    auto it = meshes_.find(name);
    if (it != meshes_.end()) return *it->second;
    const Mesh m = loadMesh(name);
    auto buffers = std::make_unique<MeshBuffers>(api());
    buffers->vertices.setData(GL_ARRAY_BUFFER, m.vertices.data(), m.vertices.size() * sizeof(Vertex));
    buffers->indices.setData(GL_ELEMENT_ARRAY_BUFFER, m.indices.data(), m.indices.size() * sizeof(uint32_t));
    buffers->vao.attribute(0, buffers->vertices, 3, sizeof(Vertex), offsetof(Vertex, position));
    buffers->vao.attribute(1, buffers->vertices, 3, sizeof(Vertex), offsetof(Vertex, normal));
    buffers->vao.attribute(2, buffers->vertices, 3, sizeof(Vertex), offsetof(Vertex, tangent));
    buffers->vao.attribute(3, buffers->vertices, 2, sizeof(Vertex), offsetof(Vertex, uv));
    buffers->vao.elements(buffers->indices);
    buffers->count = GLsizei(m.indices.size());
    return *meshes_.emplace(name, std::move(buffers)).first->second;
}

void Renderer::resizeTarget(int width, int height) {
    if (framebuffer_ && width == width_ && height == height_) return;
    const gl::Api& gl = api();
    auto floatTarget = [&] {
        gl::Texture2D t(gl);
        t.allocate(GL_RGBA32F, width, height, 1);
        t.setSampling(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
        return t;
    };
    color_.emplace(floatTarget());
    depth_.emplace(gl, GL_DEPTH_COMPONENT24, width, height);
    framebuffer_.emplace(gl);
    framebuffer_->attachColor(*color_);
    framebuffer_->attachDepth(*depth_);
    framebuffer_->requireComplete();
    surface_.clear();
    surfaceFramebuffer_.emplace(gl);
    for (int k = 0; k < 2; ++k) {
        surface_.push_back(floatTarget());
        surfaceFramebuffer_->attachColor(surface_.back(), k);
    }
    surfaceFramebuffer_->attachDepth(*depth_);
    surfaceFramebuffer_->setDrawBuffers(2);
    surfaceFramebuffer_->requireComplete();
    width_ = width;
    height_ = height;
}

void Renderer::prepare(const Shot& shot, const ShaderOptions& options) {
    const ShaderSources sources = shaders(shot, options);
    program(sources.vertex, sources.fragment);
    if (!sources.surfaceFragment.empty()) program(sources.surfaceVertex, sources.surfaceFragment);
}

void Renderer::drawSurfacePass(const Shot& shot, const gl::Program& p) {
    const gl::Api& gl = api();
    gl::DrawState state;
    state.framebuffer = surfaceFramebuffer_->id();
    state.viewportWidth = width_;
    state.viewportHeight = height_;
    gl::applyDrawState(gl, state);
    gl.UseProgram(p.id());
    const glm::mat4 viewProjection = shot.camera.projection(float(width_) / float(height_)) * shot.camera.view();
    const glm::vec3 forward = glm::normalize(shot.camera.target - shot.camera.position);
    const glm::vec3 light = shot.light.type == Light::Type::Point ? shot.light.position : shot.light.direction;
    gl.UniformMatrix4fv(p.uniform("uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    gl.Uniform2f(p.uniform("uUvScale"), shot.uvScale.x, shot.uvScale.y);
    // M has period 1, so only the fraction of the offset matters; taking it in double keeps a
    // 1e4-period offset from eating the float precision of uv and of its derivatives.
    gl.Uniform2f(p.uniform("uUvOffset"), float(shot.uvOffset.x - std::floor(shot.uvOffset.x)),
                 float(shot.uvOffset.y - std::floor(shot.uvOffset.y)));
    gl.Uniform3fv(p.uniform("uCameraPosition"), 1, glm::value_ptr(shot.camera.position));
    gl.Uniform3fv(p.uniform("uCameraForward"), 1, glm::value_ptr(forward));
    gl.Uniform3fv(p.uniform("uLight"), 1, glm::value_ptr(light));
    gl.Uniform1f(p.uniform("uLightIntensity"), shot.light.intensity);
    MeshBuffers& m = mesh(shot.mesh);
    gl.BindVertexArray(m.vao.id());
    gl.DrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
}

void Renderer::drawMaterialPass(const Shot& shot, const gl::Program& p) {
    const gl::Api& gl = api();
    const bool flat = shot.mode == ShotMode::Flat;
    gl::DrawState state;
    state.framebuffer = framebuffer_->id();
    state.viewportWidth = width_;
    state.viewportHeight = height_;
    // Mesh shots: shade only where the surface pass left depth < 1 (the triangle is at depth 1).
    state.depthTest = !flat;
    state.depthFunc = GL_GREATER;
    state.depthWrite = false;
    state.clearDepth = false;
    state.clearValue[0] = shot.background.r;
    state.clearValue[1] = shot.background.g;
    state.clearValue[2] = shot.background.b;
    gl::applyDrawState(gl, state);

    gl.UseProgram(p.id());
    GLint unit = 0;
    auto bind = [&](const gl::Texture2D& texture, const std::string& uniform) {
        gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl.BindTexture(GL_TEXTURE_2D, texture.id());
        gl.Uniform1i(p.uniform(uniform.c_str()), unit++);
    };
    for (size_t k = 0; k < pyramid_->textures.size(); ++k) bind(pyramid_->textures[k], fmt::format("uPyramid{}", k));
    if (offset_)
        for (size_t k = 0; k < offset_->textures.size(); ++k) bind(offset_->textures[k], fmt::format("uOffset{}", k));
    if (!flat) {
        bind(surface_[0], "uSurfaceUv");
        bind(surface_[1], "uSurfaceDirections");
    }
    gl.ActiveTexture(GL_TEXTURE0);
    gl.Uniform1f(p.uniform("uLightIntensity"), shot.light.intensity);
    gl.Uniform1i(p.uniform("uOffsetEnabled"), shot.offset ? 1 : 0);
    gl.Uniform1i(p.uniform("uShadowEnabled"), shot.shadow ? 1 : 0);
    gl.BindVertexArray(emptyVao_.id());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

double Renderer::draw(const Shot& shot, const ShaderOptions& options) {
    const ShaderSources sources = shaders(shot, options);
    const bool flat = shot.mode == ShotMode::Flat;
    const int width = flat ? flatResolution() : shot.width;
    const int height = flat ? flatResolution() : shot.height;
    if (width <= 0 || height <= 0) {  // a zero-size viewport (a minimised window) draws nothing
        width_ = height_ = 0;
        return 0.0;
    }
    const gl::Program& materialPass = program(sources.vertex, sources.fragment);
    const gl::Program* surfacePass = flat ? nullptr : &program(sources.surfaceVertex, sources.surfaceFragment);
    const auto start = std::chrono::steady_clock::now();
    resizeTarget(width, height);
    if (surfacePass) drawSurfacePass(shot, *surfacePass);
    drawMaterialPass(shot, materialPass);
    api().BindVertexArray(0);
    api().Finish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

Image Renderer::readback() const {
    Image image(width_, height_, 4);
    if (width_ == 0 || height_ == 0) return image;
    const gl::Api& gl = api();
    std::vector<float> rows(image.pixels.size());
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_->id());
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rows.data());
    const size_t row = size_t(width_) * 4;
    for (int y = 0; y < height_; ++y)  // GL rows run bottom-up; images top-down
        std::copy_n(rows.begin() + size_t(y) * row, row, image.pixels.begin() + size_t(height_ - 1 - y) * row);
    return image;
}

void Renderer::present(GLuint framebuffer, int width, int height, float exposureStops) {
    const gl::Api& gl = api();
    if (!displayProgram_)
        displayProgram_.emplace(gl, "#version 330 core\n" + std::string(glsl::fullscreen_vert),
                                "#version 330 core\n" + std::string(glsl::display_frag));
    gl::DrawState state;
    state.framebuffer = framebuffer;
    state.viewportWidth = width;
    state.viewportHeight = height;
    state.depthTest = false;
    state.clearDepth = false;
    gl::applyDrawState(gl, state);
    if (!color_ || width_ == 0 || height_ == 0) return;
    gl.UseProgram(displayProgram_->id());
    gl::bindTextures(gl, {&*color_});
    gl.Uniform1i(displayProgram_->uniform("uImage"), 0);
    gl.Uniform1f(displayProgram_->uniform("uExposureScale"), std::exp2(exposureStops));
    gl.BindVertexArray(emptyVao_.id());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindVertexArray(0);
}

}  // namespace neumip
