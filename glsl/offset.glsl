// The neural offset module (NEUMIP.md §4): r = F_off([T_off(u), ωo.x, ωo.y]), then the fixed
// function H shifts the lookup along the view: u' = u + r (ωo.x, ωo.y) / max(ωo.z, min_cos).
// With OFFSET_STEPS > 1 the depth is read again where the previous step landed (fixed-point
// steps u_{k+1} = u + r(u_k) d, material.json offset.steps; model/offset.cpp).
// offsetNetwork() is generated with the material's weights baked in, sampleOffsetTexture() and
// its samplers uOffset0.. with one fetch per RGBA texture (render/shader_source.cpp).
// `depth` receives the last step's r, which the light read follows.
vec2 offsetUv(vec2 uv, float level, vec3 wo, out float depth) {
    float offsetLevel = min(level, float(OFFSET_LEVELS - 1));
    vec2 lookup = uv;
    depth = 0.0;
    for (int step = 0; step < OFFSET_STEPS; ++step) {
        vec4 t[OFFSET_TEXTURES];
        sampleOffsetTexture(lookup, offsetLevel, t);
        depth = offsetNetwork(t, wo.xy);
        lookup = uv + depth * wo.xy / offsetCosine(wo.z, OFFSET_MIN_COS);
    }
    return lookup;
}
