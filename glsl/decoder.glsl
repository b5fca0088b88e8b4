// The decoder F and its output head (NEUMIP.md §5, material/layout.h). decoderNetwork() is
// generated with the material's weights baked in and its direction inputs in the file's order;
// yuvToRgb, kShadowFloor and kMaxLogRadiance are generated from material/layout.h.
vec3 applyHead(float y[HEAD_OUTPUTS], bool shadow) {
#if HEAD_YUV_EXP_SHADOW
    vec3 logRgb = yuvToRgb(y[0], y[1], y[2]);
    vec3 factor = shadow ? kShadowFloor + sigmoid(vec3(y[3], y[4], y[5])) : vec3(1.0);
    return max(vec3(0.0), (boundedExp(logRgb) - 1.0) * factor);
#else
    return vec3(y[0], y[1], y[2]);
#endif
}

// `lightLatent`: the light reads' lookups; a network without the light read does not read them.
vec3 decode(vec3 wi, vec3 wo, vec4 latent[LATENT_TEXTURES], vec4 lightLatent[LIGHT_READS * LATENT_TEXTURES], bool shadow) {
    float y[HEAD_OUTPUTS];
    decoderNetwork(wi, wo, latent, lightLatent, y);
    vec3 rgb = applyHead(y, shadow);
#if COSINE_FACTORED
    rgb *= wi.z;  // the head gives M / cos θi
#endif
    return rgb;
}
