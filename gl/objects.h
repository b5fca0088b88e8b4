#pragma once
// One RAII class per GL object (move-only; deleted with the Api that made it). Objects do not
// bind themselves behind the caller's back except where GL needs a binding to edit them; draw-time
// state lives in gl/state.h.
#include <string>
#include <utility>
#include <vector>

#include "gl/context.h"

namespace neumip::gl {

class Object {
public:
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    Object(Object&& o) noexcept : api_(o.api_), id_(std::exchange(o.id_, 0)) {}
    GLuint id() const { return id_; }

protected:
    Object(const Api& api, GLuint id) : api_(&api), id_(id) {}
    Object() = default;
    const Api* api_ = nullptr;
    GLuint id_ = 0;
};

class Buffer : public Object {
public:
    explicit Buffer(const Api& api);
    Buffer(Buffer&&) = default;
    ~Buffer();
    void setData(GLenum target, const void* data, size_t bytes, GLenum usage = GL_STATIC_DRAW);
};

class VertexArray : public Object {
public:
    explicit VertexArray(const Api& api);
    VertexArray(VertexArray&&) = default;
    ~VertexArray();
    // Float attribute `index` read from `buffer` (interleaved: stride and offset in bytes).
    void attribute(GLuint index, const Buffer& buffer, int components, size_t stride, size_t offset);
    void elements(const Buffer& indices);
};

class Texture2D : public Object {
public:
    explicit Texture2D(const Api& api);
    Texture2D(Texture2D&&) = default;
    ~Texture2D();
    // Immutable storage with `levels` MIP levels, then one call per level to fill it.
    void allocate(GLenum internalFormat, int width, int height, int levels);
    void upload(int level, int width, int height, GLenum format, const float* data);
    void setSampling(GLenum minFilter, GLenum magFilter, GLenum wrap);
};

class Renderbuffer : public Object {
public:
    Renderbuffer(const Api& api, GLenum internalFormat, int width, int height);
    Renderbuffer(Renderbuffer&&) = default;
    ~Renderbuffer();
};

class Framebuffer : public Object {
public:
    explicit Framebuffer(const Api& api);
    Framebuffer(Framebuffer&&) = default;
    ~Framebuffer();
    void attachColor(const Texture2D& texture, int index = 0);
    void setDrawBuffers(int count);  // color attachments 0 .. count-1
    void attachDepth(const Renderbuffer& depth);
    void requireComplete() const;  // throws std::runtime_error naming the status
};

class Program : public Object {
public:
    // Compiles and links; throws std::runtime_error with the info log and the offending lines.
    Program(const Api& api, const std::string& vertexSource, const std::string& fragmentSource);
    Program(Program&&) = default;
    ~Program();
    GLint uniform(const char* name) const;  // -1 when the compiler removed it
};

class TimerQuery : public Object {
public:
    explicit TimerQuery(const Api& api);
    TimerQuery(TimerQuery&&) = default;
    ~TimerQuery();
    void begin();
    void end();
    bool ready() const;
    double milliseconds() const;  // blocks until the result is there
};

}  // namespace neumip::gl
