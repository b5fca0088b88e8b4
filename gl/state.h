#pragma once
// The fixed-function state of a draw, set in one place: every pass says what it needs here
// instead of toggling GL state where it happens to be.
#include <initializer_list>

#include "gl/objects.h"

namespace neumip::gl {

struct DrawState {
    GLuint framebuffer = 0;  // 0: the window's
    int viewportWidth = 0;
    int viewportHeight = 0;
    bool depthTest = true;
    GLenum depthFunc = GL_LESS;
    bool depthWrite = true;
    bool cullBackFaces = false;  // clockwise triangles (counter-clockwise ones are front faces)
    bool clearColor = true;
    bool clearDepth = true;
    float clearValue[4] = {0, 0, 0, 0};
    // Only rows [scissorY, scissorY + scissorHeight) of the viewport (GL rows, bottom up) are
    // drawn and cleared; scissorHeight < 0: all of it.
    int scissorY = 0;
    int scissorHeight = -1;
};

// Applies the whole DrawState (and clears what it asks); blending and sRGB conversion are always
// off in this renderer.
void applyDrawState(const Api& gl, const DrawState& state);

// Binds `textures` to units 0, 1, ... in order.
void bindTextures(const Api& gl, std::initializer_list<const Texture2D*> textures);

}  // namespace neumip::gl
