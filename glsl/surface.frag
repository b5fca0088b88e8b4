// Surface pass for mesh shots drawn in two passes: per pixel of the mesh, the surface point
// (surface_point.glsl) written to two float targets that the material pass (neumip.frag) reads
// back one texel per pixel.
layout(location = 0) out vec4 surfaceUv;          // uv, level, irradiance scale (0: faces away)
layout(location = 1) out vec4 surfaceDirections;  // ωi.xy, ωo.xy in the local frame

void main() {
    SurfacePoint s = surfacePoint();
    surfaceUv = vec4(s.uv, s.level, s.irradianceScale);
    surfaceDirections = vec4(s.wi.xy, s.wo.xy);
}
