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

// What a back end with a window shows: its default framebuffer (GL framebuffer 0).
class Surface {
public:
    virtual ~Surface() = default;
    struct Size {
        int width = 0, height = 0;
    };
    virtual Size framebufferSize() const = 0;  // pixels; 0 x 0 while minimised
    virtual void present() = 0;                // swaps the back buffer to the screen
    virtual void setVsync(bool on) = 0;        // the swap interval: 1 or 0
};

class Platform {
public:
    virtual ~Platform() = default;
    virtual const char* name() const = 0;         // "osmesa", "egl-surfaceless", "egl-device", "glfw"
    virtual void* procAddress(const char* function) const = 0;
    virtual void makeCurrent() = 0;
    // The window's surface; null for headless back ends, which render to framebuffer objects.
    virtual Surface* surface() { return nullptr; }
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
// GLFW is initialised once for all its platforms: the first one to start calls glfwInit, the
// last one to end glfwTerminate (gl/platform_glfw.h also hands out the window itself).
std::unique_ptr<Platform> createGlfwPlatform(const PlatformOptions& options);

}  // namespace neumip::gl
