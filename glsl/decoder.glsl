// The decoder F and its output head (NEUMIP.md §5). decoderNetwork() is generated with the
// material's weights baked in; its input order is [ωi.x, ωi.y, ωo.x, ωo.y, v_0 .. v_{c-1}].
vec3 applyHead(float y[HEAD_OUTPUTS], bool shadow) {
#if HEAD_YUV_EXP_SHADOW
    float Y = y[0], U = y[1], V = y[2];
    vec3 logRgb = vec3(Y + 1.13983 * V, Y - 0.39465 * U - 0.58060 * V, Y + 2.03211 * U);
    vec3 factor = shadow ? 0.1 + sigmoid(vec3(y[3], y[4], y[5])) : vec3(1.0);
    return max(vec3(0.0), (boundedExp(logRgb) - 1.0) * factor);
#else
    return vec3(y[0], y[1], y[2]);
#endif
}

vec3 decode(vec3 wi, vec3 wo, vec4 latent[LATENT_TEXTURES], bool shadow) {
    float y[HEAD_OUTPUTS];
    decoderNetwork(wi.xy, wo.xy, latent, y);
    return applyHead(y, shadow);
}
