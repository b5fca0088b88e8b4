#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gl/platform.h"

namespace neumip::gl {
namespace {

std::string eglErrorName(EGLint e) { return fmt::format("EGL error 0x{:04x}", e); }

template <typename F>
F eglFunction(const char* name) {
    return reinterpret_cast<F>(eglGetProcAddress(name));
}

// Headless EGL: a GPU through the device platform when there is one, otherwise Mesa's
// surfaceless platform (llvmpipe). No surface: rendering goes to framebuffer objects.
class EglPlatform final : public Platform {
public:
    // A failed start releases what it made: no destructor runs after a throwing constructor.
    EglPlatform() {
        try {
            start();
        } catch (...) {
            release();
            throw;
        }
    }
    ~EglPlatform() override { release(); }
    const char* name() const override { return name_; }
    void* procAddress(const char* function) const override {
        return reinterpret_cast<void*>(eglGetProcAddress(function));
    }
    void makeCurrent() override {
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw ContextError("eglMakeCurrent: " + eglErrorName(eglGetError()));
    }

private:
    void start() {
        const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!clientExtensions) throw ContextError("EGL has no client extensions (no EGL 1.5 platform support)");
        auto getPlatformDisplay = eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
        if (!getPlatformDisplay) throw ContextError("eglGetPlatformDisplayEXT is missing");
        std::string reasons;
        if (std::strstr(clientExtensions, "EGL_EXT_platform_device")) {
            if (tryDevice(getPlatformDisplay)) return;
            reasons += "no hardware EGL device; ";
        }
        if (std::strstr(clientExtensions, "EGL_MESA_platform_surfaceless")) {
            display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            name_ = "egl-surfaceless";
            std::string why;
            if (display_ != EGL_NO_DISPLAY && initialise(why)) return;
            release();
            reasons += "surfaceless: " + why;
        } else {
            reasons += "EGL_MESA_platform_surfaceless is not supported";
        }
        throw ContextError(reasons);
    }
    void release() {
        if (display_ == EGL_NO_DISPLAY) return;
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        eglTerminate(display_);
        display_ = EGL_NO_DISPLAY;
        context_ = EGL_NO_CONTEXT;
    }
    bool tryDevice(PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay) {
        auto queryDevices = eglFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
        auto queryDeviceString = eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
        if (!queryDevices || !queryDeviceString) return false;
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (!queryDevices(16, devices, &count)) return false;
        for (EGLint k = 0; k < count; ++k) {
            const char* ext = queryDeviceString(devices[k], EGL_EXTENSIONS);
            if (ext && std::strstr(ext, "EGL_MESA_device_software")) continue;  // llvmpipe: use surfaceless
            display_ = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[k], nullptr);
            name_ = "egl-device";
            std::string why;
            if (display_ != EGL_NO_DISPLAY && initialise(why)) return true;
            release();
        }
        return false;
    }
    bool initialise(std::string& why) {
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display_, &major, &minor)) {
            why = "eglInitialize: " + eglErrorName(eglGetError());
            return false;
        }
        if (!eglBindAPI(EGL_OPENGL_API)) {
            why = "eglBindAPI(EGL_OPENGL_API): " + eglErrorName(eglGetError());
            return false;
        }
        for (int minorVersion : {5, 3}) {
            const int majorVersion = minorVersion == 5 ? 4 : 3;
            const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, majorVersion, EGL_CONTEXT_MINOR_VERSION, minorVersion,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
            context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
            if (context_ != EGL_NO_CONTEXT) break;
        }
        if (context_ == EGL_NO_CONTEXT) {
            why = "eglCreateContext (GL 4.5 / 3.3 core, no config): " + eglErrorName(eglGetError());
            return false;
        }
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            why = "eglMakeCurrent without a surface: " + eglErrorName(eglGetError());
            return false;
        }
        return true;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    const char* name_ = "egl";
};

}  // namespace

std::unique_ptr<Platform> createEglPlatform() { return std::make_unique<EglPlatform>(); }

}  // namespace neumip::gl
