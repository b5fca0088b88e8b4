// The mesostructure's surface BRDF, the same formula as reference/brdf.cpp: a Lambert lobe and
// a GGX lobe (Smith masking-shadowing, Schlick Fresnel) mixed by ks:
//   f = (1 - ks) ρ / π + ks F(ωi·h) D(h) G1(ωi) G1(ωo) / (4 cosθi cosθo).
// Directions and the normal n are in one frame; f = 0 unless both directions are above n.
const float kPi = 3.14159265358979323846;

float ggxD(float cosH, float alpha) {
    float a2 = alpha * alpha;
    float t = cosH * cosH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * t * t);
}

float smithG1(float c, float alpha) {
    float a2 = alpha * alpha;
    return 2.0 * c / (c + sqrt(a2 + (1.0 - a2) * c * c));
}

vec3 schlick(vec3 f0, float cosD) {
    float m = 1.0 - clamp(cosD, 0.0, 1.0);
    float m2 = m * m;
    return f0 + (vec3(1.0) - f0) * (m2 * m2 * m);
}

vec3 surfaceBrdf(vec3 n, vec3 wi, vec3 wo, vec3 albedo, float ks, vec3 f0, float roughness) {
    float cosI = dot(n, wi), cosO = dot(n, wo);
    if (cosI <= 0.0 || cosO <= 0.0) return vec3(0.0);
    vec3 f = (1.0 - ks) * albedo / kPi;
    if (ks > 0.0) {
        vec3 h = normalize(wi + wo);
        float alpha = max(roughness, 1e-4);  // α = 0 is a delta lobe, not supported
        float g2 = smithG1(cosI, alpha) * smithG1(cosO, alpha);
        f += ks * schlick(f0, dot(wi, h)) * (ggxD(dot(n, h), alpha) * g2 / (4.0 * cosI * cosO));
    }
    return f;
}
