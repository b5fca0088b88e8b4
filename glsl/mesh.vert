// Vertex stage for meshes with a tangent frame: everything is passed on in world space; the
// fragment stage builds the local frame (frame.glsl).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aTangent;
layout(location = 3) in vec2 aUv;

uniform mat4 uViewProjection;
uniform vec2 uUvScale;
uniform vec2 uUvOffset;  // reduced modulo the period on the CPU, so large offsets keep precision

out vec3 vPosition;
out vec3 vNormal;
out vec3 vTangent;
out vec2 vUv;

void main() {
    vPosition = aPosition;
    vNormal = aNormal;
    vTangent = aTangent;
    vUv = aUv * uUvScale + uUvOffset;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
