#include "gl/state.h"

namespace neumip::gl {

void applyDrawState(const Api& gl, const DrawState& s) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    gl.Viewport(0, 0, s.viewportWidth, s.viewportHeight);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_FRAMEBUFFER_SRGB);
    if (s.depthTest) {
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
    } else {
        gl.Disable(GL_DEPTH_TEST);
    }
    if (s.clear) {
        gl.ClearColor(s.clearColor[0], s.clearColor[1], s.clearColor[2], s.clearColor[3]);
        gl.ClearDepth(1.0);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
}

void bindTextures(const Api& gl, std::initializer_list<const Texture2D*> textures) {
    GLenum unit = 0;
    for (const Texture2D* t : textures) {
        gl.ActiveTexture(GL_TEXTURE0 + unit++);
        gl.BindTexture(GL_TEXTURE_2D, t ? t->id() : 0);
    }
    gl.ActiveTexture(GL_TEXTURE0);
}

}  // namespace neumip::gl
