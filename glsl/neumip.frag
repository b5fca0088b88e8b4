// NeuMIP fragment stage: frame -> directions -> footprint level -> neural offset -> pyramid
// lookup -> decoder. The generated header before this file fixes what this scene needs
// (FLAT, HAS_OFFSET, POINT_LIGHT, ORTHOGRAPHIC, VIEW_*, folded constants).
#if FLAT
in vec2 vScreen;
#else
in vec3 vPosition;
in vec3 vNormal;
in vec3 vTangent;
in vec2 vUv;
uniform vec3 uCameraPosition;
uniform vec3 uCameraForward;
uniform vec3 uLight;  // direction to the light, or its position (POINT_LIGHT)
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
    vec2 uv = vUv;
    float level = footprintLevel(uv);  // before any branch: it takes derivatives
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
#ifdef CONST_WI
    vec3 wi = CONST_WI;
#else
    vec3 wi = toLocal(frame, toLight);
#endif
#ifdef CONST_WO
    vec3 wo = CONST_WO;
#else
    vec3 wo = toLocal(frame, toEye);
#endif
    if (wi.z <= 0.0 || wo.z <= 0.0) {  // the surface faces away: M = 0 (NEUMIP.md §1)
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
