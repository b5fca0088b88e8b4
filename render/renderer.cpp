#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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
    float convexRadius = 0.0f;  // Mesh::convexRadius
    explicit MeshBuffers(const gl::Api& gl) : vertices(gl), indices(gl), vao(gl) {}
};

Renderer::Renderer(gl::Context& context) : context_(context), emptyVao_(context.api()) {}
Renderer::~Renderer() = default;

void Renderer::setMaterial(const Material& material, LatentPrecision precision) {
    material_ = &material;
    classic_ = nullptr;
    identity_ = identifyMaterial(material);
    pyramid_ = uploadLatents(api(), material.pyramid, precision);
    offset_ = material.offset ? uploadLatents(api(), material.offset->texture, precision) : GpuLatents{};
}

void Renderer::setMaterial(const ClassicMaterial& material) {
    validateClassicMaterial(material, "classic material '" + material.name + "'");
    material_ = nullptr;
    classic_ = &material;
    identity_ = identifyMaterial(material);
    pyramid_ = uploadLatents(api(), material.maps, LatentPrecision::Float);
    offset_ = {};
}

ProgramKey Renderer::programKey(const Shot& shot, const ShaderOptions& options) const {
    if (!material_ && !classic_) throw std::logic_error("Renderer: draw or prepare before setMaterial");
    return neumip::programKey(identity_, shot, options);
}

bool Renderer::hasProgram(const Shot& shot, const ShaderOptions& options) const {
    return programs_.count(programKey(shot, options)) != 0;
}

int Renderer::flatResolution() const { return classic_ ? classic_->maps.resolution : material_->pyramid.resolution; }

const Renderer::Programs& Renderer::programs(const Shot& shot, const ShaderOptions& options) {
    using Clock = std::chrono::steady_clock;
    const ProgramKey key = programKey(shot, options);
    last_ = {};
    if (auto it = programs_.find(key); it != programs_.end()) return it->second;
    const auto start = Clock::now();
    const ShaderSources sources =
        classic_ ? generateClassicShaders(*classic_, shot, options) : generateShaders(*material_, shot, options);
    const auto generated = Clock::now();
    Programs p;
    p.material = gl::Program(api(), sources.vertex, sources.fragment);
    if (!sources.surfaceFragment.empty()) p.surface = gl::Program(api(), sources.surfaceVertex, sources.surfaceFragment);
    last_.compiled = true;
    last_.sourceMs = std::chrono::duration<double, std::milli>(generated - start).count();
    last_.compileMs = std::chrono::duration<double, std::milli>(Clock::now() - generated).count();
    return programs_.emplace(key, std::move(p)).first->second;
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
    buffers->convexRadius = m.convexRadius;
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
    color_ = floatTarget();
    // present() scales the image to the window: bilinear, so that a frame rendered at a reduced
    // size while the user drags (neumip-view) is not blocky. Readback and the tests read texels.
    color_.setSampling(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
    depth_ = gl::Renderbuffer(gl, GL_DEPTH_COMPONENT24, width, height);
    framebuffer_ = gl::Framebuffer(gl);
    framebuffer_.attachColor(color_);
    framebuffer_.attachDepth(depth_);
    framebuffer_.requireComplete();
    surface_.clear();
    surfaceFramebuffer_ = gl::Framebuffer(gl);
    for (int k = 0; k < 2; ++k) {
        surface_.push_back(floatTarget());
        surfaceFramebuffer_.attachColor(surface_.back(), k);
    }
    surfaceFramebuffer_.attachDepth(depth_);
    surfaceFramebuffer_.setDrawBuffers(2);
    surfaceFramebuffer_.requireComplete();
    width_ = width;
    height_ = height;
}

void Renderer::prepare(const Shot& shot, const ShaderOptions& options) { programs(shot, options); }

void Renderer::setSurfaceUniforms(const Shot& shot, const gl::Program& p) {
    const gl::Api& gl = api();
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
}

// A closed convex mesh whose ball lies whole beyond the near plane shows only front faces (every
// view ray enters through one before it could reach a back face): culling the back faces then
// changes no pixel and saves rasterising and shading the hidden half of the sphere.
bool Renderer::backFacesHidden(const Shot& shot) {
    const MeshBuffers& m = mesh(shot.mesh);
    if (m.convexRadius <= 0.0f) return false;
    const glm::vec3 forward = glm::normalize(shot.camera.target - shot.camera.position);
    return glm::dot(-shot.camera.position, forward) - m.convexRadius > shot.camera.nearPlane();
}

void Renderer::drawMesh(const Shot& shot) {
    MeshBuffers& m = mesh(shot.mesh);
    api().BindVertexArray(m.vao.id());
    api().DrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
}

void Renderer::drawSurfacePass(const Shot& shot, const gl::Program& p) {
    gl::DrawState state;
    state.framebuffer = surfaceFramebuffer_.id();
    state.viewportWidth = width_;
    state.viewportHeight = height_;
    state.cullBackFaces = backFacesHidden(shot);
    state.scissorY = bandY_, state.scissorHeight = bandHeight_;
    // The material pass shades only pixels this pass covered (depth < 1), where it wrote every
    // target: the targets need no clear, only the depth.
    state.clearColor = false;
    gl::applyDrawState(api(), state);
    api().UseProgram(p.id());
    setSurfaceUniforms(shot, p);
    drawMesh(shot);
}

void Renderer::drawMaterialPass(const Shot& shot, const gl::Program& p, bool forward) {
    const gl::Api& gl = api();
    const bool flat = shot.mode == ShotMode::Flat;
    gl::DrawState state;
    state.framebuffer = framebuffer_.id();
    state.viewportWidth = width_;
    state.viewportHeight = height_;
    // A forward pass depth-tests the mesh itself (the default state). Two-pass mesh shots: shade
    // only where the surface pass left depth < 1 (the triangle is at depth 1).
    if (forward) {
        state.cullBackFaces = backFacesHidden(shot);
    } else {
        state.depthTest = !flat;
        state.depthFunc = GL_GREATER;
        state.depthWrite = false;
        state.clearDepth = false;
    }
    state.clearValue[0] = shot.background.r;
    state.clearValue[1] = shot.background.g;
    state.clearValue[2] = shot.background.b;
    state.scissorY = bandY_, state.scissorHeight = bandHeight_;
    gl::applyDrawState(gl, state);

    gl.UseProgram(p.id());
    GLint unit = 0;
    auto bind = [&](const gl::Texture2D& texture, const std::string& uniform) {
        gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl.BindTexture(GL_TEXTURE_2D, texture.id());
        gl.Uniform1i(p.uniform(uniform.c_str()), unit++);
    };
    for (size_t k = 0; k < pyramid_.textures.size(); ++k) bind(pyramid_.textures[k], fmt::format("uPyramid{}", k));
    for (size_t k = 0; k < offset_.textures.size(); ++k) bind(offset_.textures[k], fmt::format("uOffset{}", k));
    if (!flat && !forward) {
        bind(surface_[0], "uSurfaceUv");
        bind(surface_[1], "uSurfaceDirections");
    }
    gl.ActiveTexture(GL_TEXTURE0);
    gl.Uniform1f(p.uniform("uLightIntensity"), shot.light.intensity);
    gl.Uniform1i(p.uniform("uOffsetEnabled"), shot.offset ? 1 : 0);
    gl.Uniform1i(p.uniform("uShadowEnabled"), shot.shadow ? 1 : 0);
    if (forward) {
        setSurfaceUniforms(shot, p);
        drawMesh(shot);
        return;
    }
    gl.BindVertexArray(emptyVao_.id());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

double Renderer::draw(const Shot& shot, const ShaderOptions& options, ImageRows rows) {
    programKey(shot, options);  // no material: throws, whatever the size
    const bool flat = shot.mode == ShotMode::Flat;
    const int width = flat ? flatResolution() : shot.width;
    const int height = flat ? flatResolution() : shot.height;
    if (width <= 0 || height <= 0) {  // a zero-size viewport (a minimised window) draws nothing
        width_ = height_ = 0;
        rowsDrawn_ = 0;
        previous_ = {};
        last_ = {};
        return 0.0;
    }
    const int top = std::clamp(rows.top, 0, height), bottom = rows.bottom < 0 ? height : std::clamp(rows.bottom, top, height);
    const bool whole = top == 0 && bottom == height;
    const bool resized = !framebuffer_ || width != width_ || height != height_;
    if (resized && top > 0) throw std::logic_error("Renderer::draw: a band of a new size must start at the top row");
    const Programs& p = programs(shot, options);
    const auto start = std::chrono::steady_clock::now();
    // The image shown under the rows not drawn yet: kept while a banded frame is unfinished (a
    // band sequence restarted before its end still has rows of neither image in the target).
    if (whole) {
        previous_ = {};
    } else if (resized && !previous_) {
        previous_ = std::move(color_);
    }
    resizeTarget(width, height);
    bandY_ = whole ? 0 : height - bottom;
    bandHeight_ = whole ? -1 : bottom - top;
    rowsDrawn_ = bottom;
    if (p.surface) drawSurfacePass(shot, p.surface);
    drawMaterialPass(shot, p.material, shadesForward(shot, options));
    api().BindVertexArray(0);
    api().Finish();
    if (rowsDrawn_ == height) previous_ = {};
    last_.drawMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return last_.drawMs;
}

Image Renderer::readback() const {
    Image image(width_, height_, 4);
    if (width_ == 0 || height_ == 0) return image;
    const gl::Api& gl = api();
    std::vector<float> rows(image.pixels.size());
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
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
        displayProgram_ = gl::Program(gl, "#version 330 core\n" + std::string(glsl::fullscreen_vert),
                                      "#version 330 core\n" + std::string(glsl::display_frag));
    gl::DrawState state;
    state.framebuffer = framebuffer;
    state.viewportWidth = width;
    state.viewportHeight = height;
    state.depthTest = false;
    state.clearDepth = false;
    gl::applyDrawState(gl, state);
    if (!color_ || width_ == 0 || height_ == 0) return;
    gl.UseProgram(displayProgram_.id());
    gl.Uniform1i(displayProgram_.uniform("uImage"), 0);
    gl.Uniform1f(displayProgram_.uniform("uExposureScale"), std::exp2(exposureStops));
    gl.BindVertexArray(emptyVao_.id());
    if (previous_) {  // a frame drawn band by band: the image before it, then the rows drawn so far
        gl::bindTextures(gl, {&previous_});
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        const int windowRows = int(std::lround(double(rowsDrawn_) * height / height_));
        state.clearColor = false;
        state.scissorY = height - windowRows, state.scissorHeight = windowRows;
        gl::applyDrawState(gl, state);
    }
    gl::bindTextures(gl, {&color_});
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindVertexArray(0);
}

}  // namespace neumip
