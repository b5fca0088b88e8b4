#pragma once
// One OpenGL context: a back end (gl/platform.h) plus the GL functions loaded from it. Every GL
// call in the project goes through Context::api(), so two contexts never share function pointers.
#include <memory>
#include <string>
#include <vector>

#include <glad/gl.h>

#include "gl/platform.h"

namespace neumip::gl {

using Api = GladGLContext;

enum class Backend { Auto, Glfw, Egl, OsMesa };
Backend parseBackend(const std::string& name);  // "auto", "glfw", "egl", "osmesa"; throws ContextError

class Context {
public:
    explicit Context(std::unique_ptr<Platform> platform);
    const Api& api() const { return api_; }
    Platform& platform() const { return *platform_; }
    const char* backendName() const { return platform_->name(); }
    std::string renderer() const;  // GL_RENDERER
    std::string version() const;   // GL_VERSION
    void makeCurrent() { platform_->makeCurrent(); }

private:
    std::unique_ptr<Platform> platform_;
    Api api_{};
};

// Starts the requested back end; Auto tries, in order, EGL, OSMesa and a hidden GLFW window for
// headless work, or GLFW alone when a window is wanted. When none starts, the ContextError lists
// every back end tried and why it failed.
std::unique_ptr<Context> createContext(Backend backend, const PlatformOptions& options = {});

}  // namespace neumip::gl
