// What the material pass knows at a pixel: uv, footprint level, ωi and ωo in the local frame and
// the light's irradiance scale. Flat shots take them from the generated constants; mesh shots
// drawn in two passes from the surface pass (surface.frag), one texel per pixel, so each pixel is
// shaded once however small its triangles; a forward pass (FORWARD: the plane, whose two
// triangles waste no lanes) from surface_point.glsl, in the mesh draw itself.
#if !FLAT
// z of a unit direction above the surface from its xy. Only the offset module and the factored
// cosine read it; where the square root is ill-conditioned (z near 0) the clamp max(ωo.z,
// min_cos) takes over for the offset, and the cosine goes to 0 continuously.
float upperZ(vec2 xy) { return sqrt(max(1.0 - dot(xy, xy), 0.0)); }
#endif
#if !FLAT && !FORWARD
uniform sampler2D uSurfaceUv;          // uv, level, irradiance scale (0: faces away)
uniform sampler2D uSurfaceDirections;  // ωi.xy, ωo.xy in the local frame
#endif
#if FLAT
uniform float uLightIntensity;
#endif

struct PassInputs {
    vec2 uv;
    float level;
    vec3 wi, wo;
    float irradianceScale;  // mesh shots: 0 where the surface faces the light or viewer away
};

PassInputs passInputs() {
    PassInputs p;
#if FLAT
    p.uv = gl_FragCoord.xy / float(PYRAMID_RESOLUTION);
    p.level = FLAT_LEVEL;
    p.wi = FLAT_WI;
    p.wo = FLAT_WO;
    p.irradianceScale = uLightIntensity;
#else
#if FORWARD
    SurfacePoint s = surfacePoint();
    p.uv = s.uv;
    p.level = s.level;
    p.irradianceScale = s.irradianceScale;
    // Only the xy of the directions, like the two-pass path, so both give the same bits.
    vec4 directions = vec4(s.wi.xy, s.wo.xy);
#else
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 surface = texelFetch(uSurfaceUv, pixel, 0);
    p.uv = surface.xy;
    p.level = surface.z;
    p.irradianceScale = surface.w;
    vec4 directions = texelFetch(uSurfaceDirections, pixel, 0);
#endif
#ifdef CONST_WI
    p.wi = CONST_WI;
#else
    p.wi = vec3(directions.xy, upperZ(directions.xy));
#endif
#ifdef CONST_WO
    p.wo = CONST_WO;
#else
    p.wo = vec3(directions.zw, upperZ(directions.zw));
#endif
#endif
    return p;
}

// Mesh shots: a surface facing away from the light or the viewer has M = 0 (NEUMIP.md §1).
bool facesAway(PassInputs p) {
#if FLAT
    return false;
#else
    return p.irradianceScale <= 0.0;
#endif
}

vec3 falseColor(float t) {  // level view: blue (level 0) -> green -> red (coarsest)
    t = clamp(t, 0.0, 1.0);
    return clamp(vec3(2.0 * t - 1.0, 1.0 - abs(2.0 * t - 1.0), 1.0 - 2.0 * t), 0.0, 1.0);
}
