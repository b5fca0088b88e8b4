// Surface pass for mesh shots: per pixel of the mesh, the local frame, ωi and ωo in it, the
// footprint level of the un-offset uv and the light's irradiance scale, written to two float
// targets that the material pass (neumip.frag) reads back one texel per pixel.
in vec3 vPosition;
in vec3 vNormal;
in vec3 vTangent;
in vec2 vUv;
uniform vec3 uCameraPosition;
uniform vec3 uCameraForward;
uniform vec3 uLight;  // direction to the light, or its position (POINT_LIGHT)
uniform float uLightIntensity;

layout(location = 0) out vec4 surfaceUv;          // uv, level, irradiance scale (0: faces away)
layout(location = 1) out vec4 surfaceDirections;  // ωi.xy, ωo.xy in the local frame

void main() {
    float level = footprintLevel(vUv);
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
    vec3 wi = toLocal(frame, toLight), wo = toLocal(frame, toEye);
    // A surface facing away from the light or the viewer has M = 0 (NEUMIP.md §1): marked by a
    // zero irradiance scale, so the material pass needs only the xy of the directions.
    bool facing = wi.z > 0.0 && wo.z > 0.0;
    surfaceUv = vec4(vUv, level, facing ? irradianceScale : 0.0);
    surfaceDirections = vec4(wi.xy, wo.xy);
}
