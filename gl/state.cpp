#include "gl/state.h"

namespace neumip::gl {

void applyDrawState(const Api& gl, const DrawState& s) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    gl.Viewport(0, 0, s.viewportWidth, s.viewportHeight);
    gl.Disable(GL_BLEND);
    if (s.cullBackFaces) {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_BACK);
        gl.FrontFace(GL_CCW);
    } else {
        gl.Disable(GL_CULL_FACE);
    }
    if (s.scissorHeight >= 0) {
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(0, s.scissorY, s.viewportWidth, s.scissorHeight);
    } else {
        gl.Disable(GL_SCISSOR_TEST);
    }
    gl.Disable(GL_FRAMEBUFFER_SRGB);
    if (s.depthTest) {
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(s.depthFunc);
    } else {
        gl.Disable(GL_DEPTH_TEST);
    }
    gl.DepthMask(s.depthWrite ? GL_TRUE : GL_FALSE);
    GLbitfield clear = 0;
    if (s.clearColor) {
        gl.ClearColor(s.clearValue[0], s.clearValue[1], s.clearValue[2], s.clearValue[3]);
        clear |= GL_COLOR_BUFFER_BIT;
    }
    if (s.clearDepth) {
        gl.ClearDepth(1.0);
        clear |= GL_DEPTH_BUFFER_BIT;  // needs the depth mask on, which the line above set if wanted
    }
    if (clear) gl.Clear(clear);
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
