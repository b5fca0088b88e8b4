#include "gl/context.h"

#include <fmt/format.h>

namespace neumip::gl {

Backend parseBackend(const std::string& name) {
    if (name == "auto") return Backend::Auto;
    if (name == "glfw") return Backend::Glfw;
    if (name == "egl") return Backend::Egl;
    if (name == "osmesa") return Backend::OsMesa;
    throw ContextError(fmt::format("unknown back end \"{}\" (auto, glfw, egl, osmesa)", name));
}

Context::Context(std::unique_ptr<Platform> platform) : platform_(std::move(platform)) {
    auto load = [](void* user, const char* name) -> GLADapiproc {
        return reinterpret_cast<GLADapiproc>(static_cast<Platform*>(user)->procAddress(name));
    };
    const int version = gladLoadGLContextUserPtr(&api_, load, platform_.get());
    if (!version) throw ContextError(fmt::format("{}: could not load the OpenGL functions", platform_->name()));
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
        throw ContextError(fmt::format("{}: OpenGL {}.{} is older than the 3.3 core profile needed", platform_->name(),
                                       GLAD_VERSION_MAJOR(version), GLAD_VERSION_MINOR(version)));
}

std::string Context::renderer() const { return reinterpret_cast<const char*>(api_.GetString(GL_RENDERER)); }
std::string Context::version() const { return reinterpret_cast<const char*>(api_.GetString(GL_VERSION)); }

std::unique_ptr<Context> createContext(Backend backend, const PlatformOptions& options) {
    std::vector<Backend> order;
    if (backend != Backend::Auto) order = {backend};
    else if (options.window) order = {Backend::Glfw};
    else order = {Backend::Egl, Backend::OsMesa, Backend::Glfw};
    std::string failures;
    for (Backend b : order) {
        const char* name = b == Backend::Egl ? "egl" : b == Backend::OsMesa ? "osmesa" : "glfw";
        try {
            std::unique_ptr<Platform> p = b == Backend::Egl      ? createEglPlatform()
                                          : b == Backend::OsMesa ? createOsMesaPlatform()
                                                                 : createGlfwPlatform(options);
            return std::make_unique<Context>(std::move(p));
        } catch (const ContextError& e) {
            failures += fmt::format("\n  {}: {}", name, e.what());
        }
    }
    throw ContextError("no OpenGL back end could start; tried:" + failures);
}

}  // namespace neumip::gl
