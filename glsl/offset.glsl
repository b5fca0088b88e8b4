// The neural offset module (NEUMIP.md §4): r = F_off([T_off(u), ωo.x, ωo.y]), then the fixed
// function H shifts the lookup along the view: u' = u + r (ωo.x, ωo.y) / max(ωo.z, min_cos).
// With OFFSET_STEPS > 1 the depth is read again where the previous step landed (fixed-point
// steps u_{k+1} = u + r(u_k) d, material.json offset.steps; model/offset.cpp).
// offsetNetwork() is generated with the material's weights baked in, sampleOffsetTexture() and
// its samplers uOffset0.. with one fetch per RGBA texture (render/shader_source.cpp).
// With OFFSET_MARCH_SAMPLES > 0 the network gives a surface depth s = D sigmoid(F_off) and u' is
// where the view ray first passes below it (material.json offset.march; model/offset.cpp).
// `depth` receives the last step's r (or the march's -t at the hit), which the light read follows.
#if OFFSET_MARCH_SAMPLES > 0
float marchSurface(vec2 uv, float t, vec2 d, float level, vec3 wo) {
    vec4 tex[OFFSET_TEXTURES];
    sampleOffsetTexture(uv - t * d, level, tex);
    return OFFSET_MARCH_DEPTH / (1.0 + exp(-offsetNetwork(tex, wo.xy)));
}
#endif

vec2 offsetUv(vec2 uv, float level, vec3 wo, out float depth) {
    float offsetLevel = min(level, float(OFFSET_LEVELS - 1));
#if OFFSET_MARCH_SAMPLES > 0
    vec2 d = wo.xy / offsetCosine(wo.z, OFFSET_MIN_COS);
    float stepDepth = OFFSET_MARCH_DEPTH / float(OFFSET_MARCH_SAMPLES);
    float previousRay = 0.0, previousSurface = marchSurface(uv, 0.0, d, offsetLevel, wo);
    float hit = OFFSET_MARCH_DEPTH;
    for (int j = 1; j <= OFFSET_MARCH_SAMPLES; ++j) {
        float ray = float(j) * stepDepth;  // not accumulated: the last sample lands on D exactly
        float s = marchSurface(uv, ray, d, offsetLevel, wo);
        if (ray >= s) {
            float above = previousSurface - previousRay, below = ray - s;
            hit = previousRay + stepDepth * above / (above + below);
            break;
        }
        previousRay = ray;
        previousSurface = s;
    }
    depth = -hit;
    return uv - hit * d;
#else
    vec2 lookup = uv;
    depth = 0.0;
    for (int step = 0; step < OFFSET_STEPS; ++step) {
        vec4 t[OFFSET_TEXTURES];
        sampleOffsetTexture(lookup, offsetLevel, t);
        depth = offsetNetwork(t, wo.xy);
        lookup = uv + depth * wo.xy / offsetCosine(wo.z, OFFSET_MIN_COS);
    }
    return lookup;
#endif
}
