#pragma once
// One RAII class per GL object (move-constructible and move-assignable, not copyable; deleted
// with the Api that made it). Objects do not
// bind themselves behind the caller's back except where GL needs a binding to edit them; draw-time
// state lives in gl/state.h.
#include <string>
#include <utility>
#include <vector>

#include "gl/context.h"

namespace neumip::gl {

// A GL object name and the Api that made it: deleted when the object is destroyed or assigned
// over. A default-constructed object holds no name (id() == 0), like a moved-from one.
class Object {
public:
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

protected:
    // Deletes one name of the object's kind (glDeleteBuffers and the like).
    using Deleter = void (*)(const Api&, GLuint);
    Object() = default;
    Object(const Api& api, Deleter deleter) : api_(&api), deleter_(deleter) {}
    Object(Object&& o) noexcept : api_(o.api_), deleter_(o.deleter_), id_(std::exchange(o.id_, 0)) {}
    Object& operator=(Object&& o) noexcept {
        if (this != &o) {
            reset();
            api_ = o.api_;
            deleter_ = o.deleter_;
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    ~Object() { reset(); }
    void reset() {
        if (id_ && deleter_) deleter_(*api_, id_);
        id_ = 0;
    }

    const Api* api_ = nullptr;
    Deleter deleter_ = nullptr;
    GLuint id_ = 0;
};

class Buffer : public Object {
public:
    Buffer() = default;
    explicit Buffer(const Api& api);
    void setData(GLenum target, const void* data, size_t bytes, GLenum usage = GL_STATIC_DRAW);
};

class VertexArray : public Object {
public:
    VertexArray() = default;
    explicit VertexArray(const Api& api);
    // Float attribute `index` read from `buffer` (interleaved: stride and offset in bytes).
    void attribute(GLuint index, const Buffer& buffer, int components, size_t stride, size_t offset);
    void elements(const Buffer& indices);
};

class Texture2D : public Object {
public:
    Texture2D() = default;
    explicit Texture2D(const Api& api);
    // Immutable storage with `levels` MIP levels, then one call per level to fill it.
    void allocate(GLenum internalFormat, int width, int height, int levels);
    void upload(int level, int width, int height, GLenum format, const float* data);
    void setSampling(GLenum minFilter, GLenum magFilter, GLenum wrap);
};

class Renderbuffer : public Object {
public:
    Renderbuffer() = default;
    Renderbuffer(const Api& api, GLenum internalFormat, int width, int height);
};

class Framebuffer : public Object {
public:
    Framebuffer() = default;
    explicit Framebuffer(const Api& api);
    void attachColor(const Texture2D& texture, int index = 0);
    void setDrawBuffers(int count);  // color attachments 0 .. count-1
    void attachDepth(const Renderbuffer& depth);
    void requireComplete() const;  // throws std::runtime_error naming the status
};

class Program : public Object {
public:
    Program() = default;
    // Compiles and links; throws std::runtime_error with the info log and the offending lines.
    Program(const Api& api, const std::string& vertexSource, const std::string& fragmentSource);
    GLint uniform(const char* name) const;  // -1 when the compiler removed it
};

class TimerQuery : public Object {
public:
    TimerQuery() = default;
    explicit TimerQuery(const Api& api);
    void begin();
    void end();
    bool ready() const;
    double milliseconds() const;  // blocks until the result is there
};

}  // namespace neumip::gl
