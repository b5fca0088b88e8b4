// The neural offset module (NEUMIP.md §4): r = F_off([T_off(u), ωo.x, ωo.y]), then the fixed
// function H shifts the lookup along the view: u' = u + r (ωo.x, ωo.y) / max(ωo.z, min_cos).
// offsetNetwork() is generated with the material's weights baked in.
uniform sampler2D uOffset0;
#if OFFSET_TEXTURES > 1
uniform sampler2D uOffset1;
#endif
#if OFFSET_TEXTURES > 2
uniform sampler2D uOffset2;
#endif
#if OFFSET_TEXTURES > 3
uniform sampler2D uOffset3;
#endif

vec2 offsetUv(vec2 uv, float level, vec3 wo) {
    vec4 t[OFFSET_TEXTURES];
    float l = min(level, float(OFFSET_LEVELS - 1));
    t[0] = textureLod(uOffset0, uv, l);
#if OFFSET_TEXTURES > 1
    t[1] = textureLod(uOffset1, uv, l);
#endif
#if OFFSET_TEXTURES > 2
    t[2] = textureLod(uOffset2, uv, l);
#endif
#if OFFSET_TEXTURES > 3
    t[3] = textureLod(uOffset3, uv, l);
#endif
    float r = offsetNetwork(t, wo.xy);
    return uv + r * wo.xy / offsetCosine(wo.z, OFFSET_MIN_COS);
}
