#include "gl/platform_glfw.h"

#include <GLFW/glfw3.h>

#include <mutex>
#include <string>

namespace neumip::gl {
namespace {

std::string lastGlfwError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text ? text : "unknown GLFW error";
}

// glfwInit for the first user, glfwTerminate after the last: one platform ending must not
// terminate GLFW under the windows of the others.
std::mutex glfwMutex;
int glfwUserCount = 0;

class GlfwLibrary {
public:
    GlfwLibrary() {
        std::lock_guard lock(glfwMutex);
        if (glfwUserCount == 0 && !glfwInit()) throw ContextError("glfwInit: " + lastGlfwError());
        ++glfwUserCount;
    }
    ~GlfwLibrary() {
        std::lock_guard lock(glfwMutex);
        if (--glfwUserCount == 0) glfwTerminate();
    }
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

class GlfwPlatformImpl final : public GlfwPlatform {
public:
    explicit GlfwPlatformImpl(const PlatformOptions& o, GLFWwindow* share = nullptr) {
        for (int minor : {5, 3}) {
            glfwDefaultWindowHints();
            glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, minor == 5 ? 4 : 3);
            glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, minor);
            glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
            glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
            glfwWindowHint(GLFW_VISIBLE, o.window ? GLFW_TRUE : GLFW_FALSE);
            glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
            window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, share);
            if (window_) break;
        }
        // library_ ends GLFW (when this was its only user) if the constructor throws.
        if (!window_) throw ContextError("glfwCreateWindow (GL 4.5 / 3.3 core): " + lastGlfwError());
        makeCurrent();
        setVsync(o.vsync);
    }
    ~GlfwPlatformImpl() override { glfwDestroyWindow(window_); }
    const char* name() const override { return "glfw"; }
    void* procAddress(const char* function) const override {
        return reinterpret_cast<void*>(glfwGetProcAddress(function));
    }
    void makeCurrent() override { glfwMakeContextCurrent(window_); }
    GLFWwindow* window() const override { return window_; }
    Size framebufferSize() const override {
        Size s;
        glfwGetFramebufferSize(window_, &s.width, &s.height);
        return s;
    }
    void present() override { glfwSwapBuffers(window_); }
    void setVsync(bool on) override {
        makeCurrent();
        glfwSwapInterval(on ? 1 : 0);
    }

private:
    GlfwLibrary library_;  // first member: initialised before the window, ended after it
    GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<GlfwPlatform> createGlfwWindowPlatform(const PlatformOptions& options) {
    return std::make_unique<GlfwPlatformImpl>(options);
}

std::unique_ptr<GlfwPlatform> createGlfwSharedPlatform(const GlfwPlatform& window) {
    PlatformOptions o;
    o.width = o.height = 1;
    o.window = false;
    o.vsync = false;
    o.title = "neumip-compile";
    return std::make_unique<GlfwPlatformImpl>(o, window.window());
}

std::unique_ptr<Platform> createGlfwPlatform(const PlatformOptions& options) { return createGlfwWindowPlatform(options); }

int glfwUsers() {
    std::lock_guard lock(glfwMutex);
    return glfwUserCount;
}

}  // namespace neumip::gl
