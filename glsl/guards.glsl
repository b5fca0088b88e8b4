// Numeric guards, one named function each; model/guards.h holds the same, with the reasons.
// kMaxLogRadiance comes before this file, generated from material/layout.h.

float boundedExp(float x) { return exp(min(x, kMaxLogRadiance)); }
vec3 boundedExp(vec3 x) { return exp(min(x, vec3(kMaxLogRadiance))); }

float offsetCosine(float cosTheta, float minCos) { return max(cosTheta, minCos); }

vec3 sigmoid(vec3 x) { return 1.0 / (1.0 + exp(-x)); }

vec3 finiteOrZero(vec3 c) {
    // isnan/isinf may be folded away by fast-math compilers; the comparison form survives.
    bvec3 bad = bvec3(isnan(c.x) || isinf(c.x) || !(abs(c.x) < 3.0e38),
                      isnan(c.y) || isinf(c.y) || !(abs(c.y) < 3.0e38),
                      isnan(c.z) || isinf(c.z) || !(abs(c.z) < 3.0e38));
    return mix(c, vec3(0.0), bvec3(bad));
}

// Parallax occlusion mapping (classic baseline; GPU only, it has no C++ evaluation): the uv shift per unit depth is ω.xy / ω.z; at
// grazing angles the march would leave for infinity, so the cosine is held at 0.05 (a travel of at
// most 20 H per unit depth).
float parallaxCosine(float cosTheta) { return max(cosTheta, 0.05); }

// normalize(ωi + ωo), as model/guards.h's halfVector.
vec3 halfVector(vec3 wi, vec3 wo) {
    vec3 h = wi + wo;
    float l = length(h);
    return l > 1e-8 ? h / l : vec3(0.0, 0.0, 1.0);
}

// Unit vector along v; the up vector when v has no direction (a mip texel whose normals cancel).
vec3 safeNormalize(vec3 v) {
    float l = length(v);
    return l > 1e-8 ? v / l : vec3(0.0, 0.0, 1.0);
}
