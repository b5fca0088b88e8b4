// Classic baseline material pass (docs/classic.md): parallax occlusion mapping into the height
// map, a shadow ray marched back out toward the light, and the source's BRDF with the normal map,
// on the inputs of pass_inputs.glsl. Maps: uPyramid0 = (ρ, h), uPyramid1 = (n, ks),
// uPyramid2 = (f0, α), read trilinearly at the footprint level like the NeuMIP pyramid.
uniform bool uShadowEnabled;  // general shader only; a specialised one decides at generation

out vec4 fragColor;

float depthAt(vec2 uv, float level) {  // of the height field below the top plane, in units of H
    return 1.0 - textureLod(uPyramid0, uv, level).w;
}

// Steps of a march: more where the ray is more oblique (Tatarchuk's parallax occlusion mapping).
int marchSteps(float cosTheta) { return int(mix(float(POM_MAX_STEPS), float(POM_MIN_STEPS), clamp(cosTheta, 0.0, 1.0))); }

// The view ray from the top plane at uv, going down along -ωo: uv moves by uvPerDepth per unit
// of depth d (d = 1 is z = -H). The first sample below the height field ends the march; the hit
// is where the segment from the last sample above crosses the height field.
vec2 parallaxUv(vec2 uv, float level, vec3 wo, out float hitDepth) {
    vec2 uvPerDepth = -wo.xy / parallaxCosine(wo.z) * POM_DEPTH;
    int steps = marchSteps(wo.z);
    float stepDepth = 1.0 / float(steps);
    float previousRay = 0.0, previousSurface = depthAt(uv, level);
    hitDepth = 0.0;
    if (previousSurface <= 0.0) return uv;
    for (int k = 1; k <= steps; ++k) {
        float ray = float(k) * stepDepth;  // not accumulated: the last step lands on d = 1 exactly
        float surface = depthAt(uv + uvPerDepth * ray, level);
        if (ray >= surface) {
            float above = previousSurface - previousRay, below = ray - surface;
            hitDepth = mix(previousRay, ray, above / max(above + below, 1e-12));
            return uv + uvPerDepth * hitDepth;
        }
        previousRay = ray;
        previousSurface = surface;
    }
    hitDepth = 1.0;
    return uv + uvPerDepth;
}

// 1 if the ray from the hit toward the light leaves the slab without passing under the height
// field, else 0.
float parallaxShadow(vec2 hitUv, float hitDepth, float level, vec3 wi) {
    if (hitDepth <= 0.0) return 1.0;
    vec2 uvPerRise = wi.xy / parallaxCosine(wi.z) * POM_DEPTH;
    int steps = max(int(ceil(float(marchSteps(wi.z)) * hitDepth)), 1);
    float stepRise = hitDepth / float(steps);
    // Half a step of clearance, so the surface the ray starts on does not shadow itself.
    for (int k = 1; k < steps; ++k) {
        float rise = float(k) * stepRise;
        if (depthAt(hitUv + uvPerRise * rise, level) < hitDepth - rise - 0.5 * stepRise) return 0.0;
    }
    return 1.0;
}

void main() {
    PassInputs p = passInputs();
    if (facesAway(p)) {
        fragColor = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
#if VIEW_LEVEL
    fragColor = vec4(falseColor(p.level / max(float(PYRAMID_LEVELS - 1), 1.0)), 1.0);
#else
    float hitDepth;
    vec2 uv = parallaxUv(p.uv, p.level, p.wo, hitDepth);
    vec4 maps[LATENT_TEXTURES];
    samplePyramid(uv, p.level, maps);
    vec3 n = safeNormalize(maps[1].xyz);
    vec3 f = surfaceBrdf(n, p.wi, p.wo, maps[0].rgb, maps[1].w, maps[2].rgb, maps[2].w);
    float visible = SHADOW_ENABLED ? parallaxShadow(uv, hitDepth, p.level, p.wi) : 1.0;
    // M includes the cosine at the mesostructure's normal (NEUMIP.md §1) and is π times radiance
    // per unit irradiance (docs/conventions.md, "Radiance unit"): white Lambert facing the light is 1.
    vec3 rgb = kPi * f * max(dot(n, p.wi), 0.0) * visible * p.irradianceScale;
    fragColor = vec4(finiteOrZero(rgb), 1.0);
#endif
}
