// The decoder F and its output head (NEUMIP.md §5, material/layout.h). decoderNetwork() is
// generated with the material's weights baked in and its direction inputs in the file's order;
// yuvToRgb, kShadowFloor and kMaxLogRadiance are generated from material/layout.h.
#if HEAD_GGX_LOBE
// The GGX distribution D(n, h) of the yuv_exp_shadow_ggx head, as model/decoder.cpp's ggxLobe.
float ggxLobe(float y[HEAD_OUTPUTS], vec3 h) {
    vec3 n = normalize(vec3(y[9], y[10], 1.0));
    float alpha = kLobeMinAlpha + (1.0 - kLobeMinAlpha) * sigmoid(y[11]);
    float a2 = alpha * alpha, c = dot(n, h);
    vec3 s = cross(n, h);
    float t = c > 0.0 ? dot(s, s) + c * c * a2 : 1.0;  // 1 - c² (1 - α²) without cancellation
    return a2 / (3.14159265358979 * t * t);
}
#endif

vec3 applyHead(float y[HEAD_OUTPUTS], bool shadow, vec3 h) {
#if HEAD_YUV_EXP_SHADOW
    vec3 logRgb = yuvToRgb(y[0], y[1], y[2]);
    vec3 factor = shadow ? kShadowFloor + sigmoid(vec3(y[3], y[4], y[5])) : vec3(1.0);
#if HEAD_GGX_LOBE
    vec3 lobe = boundedExp(vec3(y[6], y[7], y[8]) + kLobeLogBias) * ggxLobe(y, h);
#else
    vec3 lobe = vec3(0.0);
#endif
    return max(vec3(0.0), (boundedExp(logRgb) - 1.0 + lobe) * factor);
#else
    return vec3(y[0], y[1], y[2]);
#endif
}

vec3 decode(vec3 wi, vec3 wo, vec4 latent[LATENT_TEXTURES], bool shadow) {
    float y[HEAD_OUTPUTS];
    decoderNetwork(wi, wo, latent, y);
    vec3 rgb = applyHead(y, shadow, halfVector(wi, wo));
#if COSINE_FACTORED
    rgb *= wi.z;  // the head gives M / cos θi
#endif
    return rgb;
}
