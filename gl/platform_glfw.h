#pragma once
// The GLFW back end, for windows (neumip-view) or a hidden window as a last headless resort.
#include "gl/platform.h"

struct GLFWwindow;

namespace neumip::gl {

class GlfwPlatform : public Platform {
public:
    virtual GLFWwindow* window() const = 0;
};

}  // namespace neumip::gl
