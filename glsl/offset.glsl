// The neural offset module (NEUMIP.md §4): r = F_off([T_off(u), ωo.x, ωo.y]), then the fixed
// function H shifts the lookup along the view: u' = u + r (ωo.x, ωo.y) / max(ωo.z, min_cos).
// offsetNetwork() is generated with the material's weights baked in, sampleOffsetTexture() and
// its samplers uOffset0.. with one fetch per RGBA texture (render/shader_source.cpp).
vec2 offsetUv(vec2 uv, float level, vec3 wo) {
    vec4 t[OFFSET_TEXTURES];
    sampleOffsetTexture(uv, min(level, float(OFFSET_LEVELS - 1)), t);
    float r = offsetNetwork(t, wo.xy);
    return uv + r * wo.xy / offsetCosine(wo.z, OFFSET_MIN_COS);
}
