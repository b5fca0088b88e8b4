#include "gl/objects.h"

#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace neumip::gl {

Buffer::Buffer(const Api& api) : Object(api, [](const Api& gl, GLuint id) { gl.DeleteBuffers(1, &id); }) {
    api.GenBuffers(1, &id_);
}
void Buffer::setData(GLenum target, const void* data, size_t bytes, GLenum usage) {
    api_->BindBuffer(target, id_);
    api_->BufferData(target, GLsizeiptr(bytes), data, usage);
}

VertexArray::VertexArray(const Api& api) : Object(api, [](const Api& gl, GLuint id) { gl.DeleteVertexArrays(1, &id); }) {
    api.GenVertexArrays(1, &id_);
}
void VertexArray::attribute(GLuint index, const Buffer& buffer, int components, size_t stride, size_t offset) {
    api_->BindVertexArray(id_);
    api_->BindBuffer(GL_ARRAY_BUFFER, buffer.id());
    api_->EnableVertexAttribArray(index);
    api_->VertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, GLsizei(stride), reinterpret_cast<void*>(offset));
}
void VertexArray::elements(const Buffer& indices) {
    api_->BindVertexArray(id_);
    api_->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.id());
}

Texture2D::Texture2D(const Api& api) : Object(api, [](const Api& gl, GLuint id) { gl.DeleteTextures(1, &id); }) {
    api.GenTextures(1, &id_);
}
void Texture2D::allocate(GLenum internalFormat, int width, int height, int levels) {
    api_->BindTexture(GL_TEXTURE_2D, id_);
    api_->TexStorage2D(GL_TEXTURE_2D, levels, internalFormat, width, height);
    api_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    api_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
}
void Texture2D::upload(int level, int width, int height, GLenum format, const float* data) {
    api_->BindTexture(GL_TEXTURE_2D, id_);
    api_->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    api_->TexSubImage2D(GL_TEXTURE_2D, level, 0, 0, width, height, format, GL_FLOAT, data);
}
void Texture2D::setSampling(GLenum minFilter, GLenum magFilter, GLenum wrap) {
    api_->BindTexture(GL_TEXTURE_2D, id_);
    api_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    api_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(magFilter));
    api_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
    api_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrap));
}

Renderbuffer::Renderbuffer(const Api& api, GLenum internalFormat, int width, int height)
    : Object(api, [](const Api& gl, GLuint id) { gl.DeleteRenderbuffers(1, &id); }) {
    api.GenRenderbuffers(1, &id_);
    api.BindRenderbuffer(GL_RENDERBUFFER, id_);
    api.RenderbufferStorage(GL_RENDERBUFFER, internalFormat, width, height);
}

Framebuffer::Framebuffer(const Api& api) : Object(api, [](const Api& gl, GLuint id) { gl.DeleteFramebuffers(1, &id); }) {
    api.GenFramebuffers(1, &id_);
}
void Framebuffer::attachColor(const Texture2D& texture, int index) {
    api_->BindFramebuffer(GL_FRAMEBUFFER, id_);
    api_->FramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + index), GL_TEXTURE_2D, texture.id(), 0);
}
void Framebuffer::setDrawBuffers(int count) {
    std::vector<GLenum> buffers;
    for (int k = 0; k < count; ++k) buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + k));
    api_->BindFramebuffer(GL_FRAMEBUFFER, id_);
    api_->DrawBuffers(GLsizei(buffers.size()), buffers.data());
}
void Framebuffer::attachDepth(const Renderbuffer& depth) {
    api_->BindFramebuffer(GL_FRAMEBUFFER, id_);
    api_->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
}
void Framebuffer::requireComplete() const {
    api_->BindFramebuffer(GL_FRAMEBUFFER, id_);
    const GLenum status = api_->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error(fmt::format("framebuffer incomplete: 0x{:04x}", status));
}

namespace {

// The info log with the source lines it points at ("0:LINE(COL)" in Mesa's messages).
std::string describeCompileError(const std::string& log, const std::string& source) {
    std::vector<std::string> lines;
    std::istringstream in(source);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::string out = log;
    std::istringstream logLines(log);
    for (std::string l; std::getline(logLines, l);) {
        int file = 0, line = 0;
        if (std::sscanf(l.c_str(), "%d:%d", &file, &line) == 2 && line >= 1 && line <= int(lines.size()))
            out += fmt::format("\n  line {}: {}", line, lines[line - 1]);
    }
    return out;
}

// The info log of a shader or a program (the two differ only in which query functions they use).
template <typename GetIv, typename GetLog>
std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
    GLint length = 0;
    getIv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    getLog(object, length, nullptr, log.data());
    return log;
}

GLuint compile(const Api& gl, GLenum stage, const std::string& source) {
    const GLuint shader = gl.CreateShader(stage);
    const char* text = source.c_str();
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = infoLog(shader, gl.GetShaderiv, gl.GetShaderInfoLog);
        gl.DeleteShader(shader);
        throw std::runtime_error(fmt::format("{} shader does not compile:\n{}",
                                             stage == GL_VERTEX_SHADER ? "vertex" : "fragment",
                                             describeCompileError(log, source)));
    }
    return shader;
}

}  // namespace

Program::Program(const Api& api, const std::string& vertexSource, const std::string& fragmentSource)
    : Object(api, [](const Api& gl, GLuint id) { gl.DeleteProgram(id); }) {
    const GLuint vs = compile(api, GL_VERTEX_SHADER, vertexSource);
    GLuint fs = 0;
    try {
        fs = compile(api, GL_FRAGMENT_SHADER, fragmentSource);
    } catch (...) {
        api.DeleteShader(vs);
        throw;
    }
    id_ = api.CreateProgram();
    api.AttachShader(id_, vs);
    api.AttachShader(id_, fs);
    api.LinkProgram(id_);
    api.DeleteShader(vs);
    api.DeleteShader(fs);
    GLint ok = 0;
    api.GetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = infoLog(id_, api.GetProgramiv, api.GetProgramInfoLog);
        reset();
        throw std::runtime_error("program does not link:\n" + log);
    }
}
GLint Program::uniform(const char* name) const { return api_->GetUniformLocation(id_, name); }

TimerQuery::TimerQuery(const Api& api) : Object(api, [](const Api& gl, GLuint id) { gl.DeleteQueries(1, &id); }) {
    api.GenQueries(1, &id_);
}
void TimerQuery::begin() { api_->BeginQuery(GL_TIME_ELAPSED, id_); }
void TimerQuery::end() { api_->EndQuery(GL_TIME_ELAPSED); }
bool TimerQuery::ready() const {
    GLint available = 0;
    api_->GetQueryObjectiv(id_, GL_QUERY_RESULT_AVAILABLE, &available);
    return available != 0;
}
double TimerQuery::milliseconds() const {
    GLuint64 ns = 0;
    api_->GetQueryObjectui64v(id_, GL_QUERY_RESULT, &ns);
    return double(ns) * 1e-6;
}

}  // namespace neumip::gl
