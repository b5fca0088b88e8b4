// NeuMIP material pass: neural offset -> pyramid lookup -> decoder, per pixel of a full-screen
// triangle. For mesh shots the surface pass (surface.frag) has already written frame-local
// directions, uv and the footprint level. The generated header before this file fixes what this
// scene needs (FLAT, HAS_OFFSET, VIEW_*, folded constants).
#if !FLAT
uniform sampler2D uSurfaceUv;          // uv, level, irradiance scale (0: faces away)
uniform sampler2D uSurfaceDirections;  // ωi.xy, ωo.xy in the local frame

// z of a unit direction above the surface from its xy. Only the offset module reads ωo.z, through
// max(ωo.z, min_cos): where the square root is ill-conditioned (z near 0) the clamp takes over.
float upperZ(vec2 xy) { return sqrt(max(1.0 - dot(xy, xy), 0.0)); }
#endif
uniform float uLightIntensity;
uniform bool uOffsetEnabled;  // general shader only; a specialised one decides at generation
uniform bool uShadowEnabled;

out vec4 fragColor;

vec3 falseColor(float t) {  // level view: blue (level 0) -> green -> red (coarsest)
    t = clamp(t, 0.0, 1.0);
    return clamp(vec3(2.0 * t - 1.0, 1.0 - abs(2.0 * t - 1.0), 1.0 - 2.0 * t), 0.0, 1.0);
}

void main() {
#if VIEW_CONSTANT  // the trivial shader: what rasterisation and the framebuffer cost alone
    fragColor = vec4(0.5, 0.5, 0.5, 1.0);
    return;
#endif
#if FLAT
    vec2 uv = gl_FragCoord.xy / float(PYRAMID_RESOLUTION);
    float level = FLAT_LEVEL;
    vec3 wi = FLAT_WI, wo = FLAT_WO;
    float irradianceScale = uLightIntensity;
#else
    // Mesh shots: the surface pass (surface.frag) left uv, level, directions and irradiance here,
    // one texel per pixel, so each pixel runs the networks once however small its triangles.
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 surface = texelFetch(uSurfaceUv, pixel, 0);
    vec2 uv = surface.xy;
    float level = surface.z;
    float irradianceScale = surface.w;
    vec4 directions = texelFetch(uSurfaceDirections, pixel, 0);
#ifdef CONST_WI
    vec3 wi = CONST_WI;
#else
    vec3 wi = vec3(directions.xy, upperZ(directions.xy));
#endif
#ifdef CONST_WO
    vec3 wo = CONST_WO;
#else
    vec3 wo = vec3(directions.zw, upperZ(directions.zw));
#endif
    if (irradianceScale <= 0.0) {  // the surface faces away: M = 0 (NEUMIP.md §1)
        fragColor = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
#endif

    vec2 lookup = uv;
#if HAS_OFFSET
    if (OFFSET_ENABLED) lookup = offsetUv(uv, level, wo);
#endif

#if VIEW_LEVEL
    fragColor = vec4(falseColor(level / max(float(PYRAMID_LEVELS - 1), 1.0)), 1.0);
#elif VIEW_OFFSET
    vec2 shift = lookup - uv;  // ±0.05 periods spans the colour range
    fragColor = vec4(clamp(0.5 + 10.0 * shift, 0.0, 1.0), 0.5, 1.0);
#else
    vec4 latent[LATENT_TEXTURES];
    samplePyramid(lookup, level, latent);
#if VIEW_LATENT
    float value = latent[LATENT_CHANNEL / 4][LATENT_CHANNEL % 4];
    fragColor = vec4(vec3(clamp(0.5 + 0.5 * value, 0.0, 1.0)), 1.0);
#else
    vec3 rgb = decode(wi, wo, latent, SHADOW_ENABLED) * irradianceScale;
    fragColor = vec4(finiteOrZero(rgb), 1.0);
#endif
#endif
}
