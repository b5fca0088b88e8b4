// NeuMIP material pass: neural offset -> pyramid lookup -> decoder, per pixel of a full-screen
// triangle, on the inputs of pass_inputs.glsl. The generated header before this file fixes what
// this scene needs (FLAT, HAS_OFFSET, VIEW_*, folded constants).
uniform bool uOffsetEnabled;  // general shader only; a specialised one decides at generation
uniform bool uShadowEnabled;

out vec4 fragColor;

void main() {
#if VIEW_CONSTANT  // the trivial shader: what rasterisation and the framebuffer cost alone
    fragColor = vec4(0.5, 0.5, 0.5, 1.0);
    return;
#endif
    PassInputs p = passInputs();
    if (facesAway(p)) {
        fragColor = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }

    vec2 lookup = p.uv;
    float depth = 0.0;
#if HAS_OFFSET
    if (OFFSET_ENABLED) lookup = offsetUv(p.uv, p.level, p.wo, depth);
#endif

#if VIEW_LEVEL
    fragColor = vec4(falseColor(p.level / max(float(PYRAMID_LEVELS - 1), 1.0)), 1.0);
#elif VIEW_OFFSET
    vec2 shift = lookup - p.uv;  // ±0.05 periods spans the colour range
    fragColor = vec4(clamp(0.5 + 10.0 * shift, 0.0, 1.0), 0.5, 1.0);
#else
    vec4 latent[LATENT_TEXTURES];
    samplePyramid(lookup, p.level, latent);
#if VIEW_LATENT
    float value = latent[LATENT_CHANNEL / 4][LATENT_CHANNEL % 4];
    fragColor = vec4(vec3(clamp(0.5 + 0.5 * value, 0.0, 1.0)), 1.0);
#else
    vec4 lightLatent[LIGHT_READS * LATENT_TEXTURES];  // read k's texture t at k * LATENT_TEXTURES + t
    for (int k = 0; k < LIGHT_READS; ++k) {
#if LIGHT_READ
        vec4 read[LATENT_TEXTURES];
        samplePyramid(lightReadUv(kLightReadScales[k], lookup, depth, p.wi), p.level, read);
#else
        vec4 read[LATENT_TEXTURES] = latent;  // lands on u' itself (or is not read by the network)
#endif
        for (int t = 0; t < LATENT_TEXTURES; ++t) lightLatent[k * LATENT_TEXTURES + t] = read[t];
    }
    vec3 rgb = decode(p.wi, p.wo, latent, lightLatent, SHADOW_ENABLED) * p.irradianceScale;
    fragColor = vec4(finiteOrZero(rgb), 1.0);
#endif
#endif
}
