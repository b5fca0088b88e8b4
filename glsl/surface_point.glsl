// The mesh's surface at this fragment: the local frame, ωi and ωo in it, the footprint level of
// the un-offset uv and the light's irradiance scale. The surface pass (surface.frag) writes it to
// its float targets; a forward material pass (FORWARD, pass_inputs.glsl) reads it directly.
in vec3 vPosition;
in vec3 vNormal;
in vec3 vTangent;
in vec2 vUv;
uniform vec3 uCameraPosition;
uniform vec3 uCameraForward;
uniform vec3 uLight;  // direction to the light, or its position (POINT_LIGHT)
uniform float uLightIntensity;

struct SurfacePoint {
    vec2 uv;
    float level;
    vec3 wi, wo;
    float irradianceScale;  // 0 where the surface faces the light or the viewer away
};

SurfacePoint surfacePoint() {
    SurfacePoint s;
    s.uv = vUv;
    s.level = footprintLevel(vUv);
#if PLANE_FRAME
    Frame frame = Frame(vec3(1.0, 0.0, 0.0), vec3(0.0, 0.0, -1.0), vec3(0.0, 1.0, 0.0));
#else
    Frame frame = tangentFrame(vNormal, vTangent);
#endif
#if ORTHOGRAPHIC
    vec3 toEye = -uCameraForward;
#else
    vec3 toEye = normalize(uCameraPosition - vPosition);
#endif
#if POINT_LIGHT
    vec3 toLight = uLight - vPosition;
    float irradianceScale = uLightIntensity / max(dot(toLight, toLight), 1e-12);
    toLight = normalize(toLight);
#else
    vec3 toLight = uLight;
    float irradianceScale = uLightIntensity;
#endif
    s.wi = toLocal(frame, toLight);
    s.wo = toLocal(frame, toEye);
    // A surface facing away from the light or the viewer has M = 0 (NEUMIP.md §1): marked by a
    // zero irradiance scale, so the deferred material pass needs only the xy of the directions.
    s.irradianceScale = s.wi.z > 0.0 && s.wo.z > 0.0 ? irradianceScale : 0.0;
    return s;
}
