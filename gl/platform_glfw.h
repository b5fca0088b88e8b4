#pragma once
// The GLFW back end, for windows (neumip-view) or a hidden window as a last headless resort. The
// window's own events (input, full screen, content scale) stay with the caller, who gets the
// GLFWwindow from the platform it created; drawing and presenting go through Surface.
#include <memory>

#include "gl/platform.h"

struct GLFWwindow;

namespace neumip::gl {

class GlfwPlatform : public Platform, public Surface {
public:
    virtual GLFWwindow* window() const = 0;
    Surface* surface() override { return this; }
};

std::unique_ptr<GlfwPlatform> createGlfwWindowPlatform(const PlatformOptions& options);

// A hidden 1x1 window whose context shares objects (programs, textures, buffers) with `window`'s,
// for compiling on another thread. Create it (and destroy it) on the thread that runs GLFW's
// events; it is current on the calling thread afterwards, so make the caller's own context current
// again before another thread takes this one.
std::unique_ptr<GlfwPlatform> createGlfwSharedPlatform(const GlfwPlatform& window);

// How many GlfwPlatforms hold GLFW initialised now (for the tests): 0 once the last has ended.
int glfwUsers();

}  // namespace neumip::gl
