// gl/: objects delete their GL name when destroyed or assigned over, a moved-from object holds
// none; GLFW is initialised once for all its platforms; a surface exists only with a window.
#include <cstdlib>
#include <utility>

#include <gtest/gtest.h>

#include "gl/objects.h"
#include "gl/platform_glfw.h"
#include "gl_fixture.h"

namespace neumip {
namespace {

TEST(GlObjects, MoveAssignmentDeletesTheOldNameAndTakesTheNew) {
    const gl::Api& gl = testing::osmesaContext().api();
    gl::Buffer a(gl), b(gl);
    a.setData(GL_ARRAY_BUFFER, nullptr, 16);  // bound once, so glIsBuffer knows the names
    b.setData(GL_ARRAY_BUFFER, nullptr, 16);
    const GLuint oldA = a.id(), oldB = b.id();
    ASSERT_TRUE(gl.IsBuffer(oldA));
    a = std::move(b);
    EXPECT_EQ(a.id(), oldB);
    EXPECT_EQ(b.id(), 0u);
    EXPECT_FALSE(b);
    EXPECT_FALSE(gl.IsBuffer(oldA)) << "the name assigned over was not deleted";
    EXPECT_TRUE(gl.IsBuffer(oldB));
    {
        gl::Buffer c = std::move(a);
        EXPECT_EQ(c.id(), oldB);
    }
    EXPECT_FALSE(gl.IsBuffer(oldB)) << "the destroyed object's name was not deleted";
    a = std::move(a);  // self-assignment after a move keeps the empty object empty
    EXPECT_EQ(a.id(), 0u);
}

TEST(GlObjects, DefaultObjectsHoldNoNameAndCanBeAssigned) {
    const gl::Api& gl = testing::osmesaContext().api();
    gl::Texture2D t;
    gl::Framebuffer f;
    gl::Program p;
    EXPECT_EQ(t.id(), 0u);
    EXPECT_FALSE(f);
    EXPECT_FALSE(p);
    t = gl::Texture2D(gl);
    t.allocate(GL_RGBA32F, 4, 4, 1);
    EXPECT_TRUE(gl.IsTexture(t.id()));
    const GLuint first = t.id();
    t = gl::Texture2D(gl);
    EXPECT_FALSE(gl.IsTexture(first));
    EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
}

TEST(GlObjects, HeadlessPlatformsHaveNoSurface) {
    EXPECT_EQ(testing::osmesaContext().platform().surface(), nullptr);
}

TEST(GlfwPlatform, InitialisedOnceForAllWindows) {
    EXPECT_EQ(gl::glfwUsers(), 0);
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
        // No display: the start fails, and leaves GLFW uninitialised.
        EXPECT_THROW(gl::createGlfwWindowPlatform({}), gl::ContextError);
        EXPECT_EQ(gl::glfwUsers(), 0);
        GTEST_SKIP() << "no display: two windows cannot be opened";
    }
    auto first = gl::createGlfwWindowPlatform({.width = 32, .height = 32});
    auto second = gl::createGlfwWindowPlatform({.width = 48, .height = 32});
    EXPECT_EQ(gl::glfwUsers(), 2);
    ASSERT_NE(second->surface(), nullptr);
    first.reset();  // must not terminate GLFW under the second window
    EXPECT_EQ(gl::glfwUsers(), 1);
    gl::Context context(std::move(second));
    EXPECT_FALSE(context.renderer().empty());
    const gl::Surface::Size size = context.platform().surface()->framebufferSize();
    EXPECT_GT(size.width, 0);
    context.platform().surface()->present();
}

}  // namespace
}  // namespace neumip
