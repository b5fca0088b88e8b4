#include "gl/platform_glfw.h"

#include <GLFW/glfw3.h>

#include <string>

namespace neumip::gl {
namespace {

std::string lastGlfwError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text ? text : "unknown GLFW error";
}

class GlfwPlatformImpl final : public GlfwPlatform {
public:
    explicit GlfwPlatformImpl(const PlatformOptions& o) {
        if (!glfwInit()) throw ContextError("glfwInit: " + lastGlfwError());
        for (int minor : {5, 3}) {
            glfwDefaultWindowHints();
            glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, minor == 5 ? 4 : 3);
            glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, minor);
            glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
            glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
            glfwWindowHint(GLFW_VISIBLE, o.window ? GLFW_TRUE : GLFW_FALSE);
            glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
            window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
            if (window_) break;
        }
        if (!window_) {
            const std::string why = lastGlfwError();
            glfwTerminate();
            throw ContextError("glfwCreateWindow (GL 4.5 / 3.3 core): " + why);
        }
        makeCurrent();
        glfwSwapInterval(o.vsync ? 1 : 0);
    }
    ~GlfwPlatformImpl() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    const char* name() const override { return "glfw"; }
    void* procAddress(const char* function) const override {
        return reinterpret_cast<void*>(glfwGetProcAddress(function));
    }
    void makeCurrent() override { glfwMakeContextCurrent(window_); }
    GLFWwindow* window() const override { return window_; }

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<Platform> createGlfwPlatform(const PlatformOptions& options) {
    return std::make_unique<GlfwPlatformImpl>(options);
}

}  // namespace neumip::gl
