#include <GL/osmesa.h>

#include <memory>
#include <type_traits>
#include <vector>

#include "gl/platform.h"

namespace neumip::gl {
namespace {

class OsMesaPlatform final : public Platform {
public:
    OsMesaPlatform() {
        // Core profile, newest first: llvmpipe gives 4.5 and refuses 4.6.
        for (int minor : {5, 3}) {
            const int major = minor == 5 ? 4 : 3;
            const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                   OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
            context_.reset(OSMesaCreateContextAttribs(attribs, nullptr));
            if (context_) break;
        }
        if (!context_) throw ContextError("OSMesaCreateContextAttribs refused GL 4.5 and 3.3 core profiles");
        makeCurrent();  // when it throws, context_ destroys the context (no destructor runs)
    }
    const char* name() const override { return "osmesa"; }
    void* procAddress(const char* function) const override {
        return reinterpret_cast<void*>(OSMesaGetProcAddress(function));
    }
    void makeCurrent() override {
        // Rendering goes to framebuffer objects; the default buffer only has to exist.
        if (!OSMesaMakeCurrent(context_.get(), buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize))
            throw ContextError("OSMesaMakeCurrent failed");
    }

private:
    static constexpr int kSize = 16;
    struct Destroy {
        void operator()(OSMesaContext c) const { OSMesaDestroyContext(c); }
    };
    std::unique_ptr<std::remove_pointer_t<OSMesaContext>, Destroy> context_;
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(kSize * kSize * 4);
};

}  // namespace

std::unique_ptr<Platform> createOsMesaPlatform() { return std::make_unique<OsMesaPlatform>(); }

}  // namespace neumip::gl
