// A triangle covering the viewport, for flat shots and display passes.
out vec2 vScreen;
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vScreen = corner;
    // At the far plane (depth 1): with GL_GREATER the material pass then shades exactly the
    // pixels the surface pass covered, and the early depth test skips the rest.
    gl_Position = vec4(corner * 2.0 - 1.0, 1.0, 1.0);
}
