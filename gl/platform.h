#pragma once
// A context back end: creates an OpenGL context and hands out its function addresses. Back ends
// know nothing of the GL API itself (gl/context.h loads it), so each can include its own
// platform headers without clashing with the loader's.
#include <memory>
#include <stdexcept>
#include <string>

namespace neumip::gl {

struct ContextError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class Platform {
public:
    virtual ~Platform() = default;
    virtual const char* name() const = 0;         // "osmesa", "egl-surfaceless", "egl-device", "glfw"
    virtual void* procAddress(const char* function) const = 0;
    virtual void makeCurrent() = 0;
};

struct PlatformOptions {
    int width = 640;            // window size (glfw); headless back ends render to framebuffers
    int height = 480;
    bool window = false;        // glfw: show a window (false: hidden, for headless use)
    bool vsync = true;
    std::string title = "neumip";
};

// Each throws ContextError with the reason when the back end cannot start.
std::unique_ptr<Platform> createOsMesaPlatform();
std::unique_ptr<Platform> createEglPlatform();
std::unique_ptr<Platform> createGlfwPlatform(const PlatformOptions& options);

}  // namespace neumip::gl
