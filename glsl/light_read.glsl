// The light read (docs/conventions.md, "The light read"; model/light_read.h): the decoder's
// further pyramid lookups, on the shadow ray of the visible point, u_L = u' - s r ωi.xy / max(ωi.z, c)
// for each scale s, with r the offset network's last depth (0 where the offset is off: u_L = u').
vec2 lightReadUv(float scale, vec2 lookup, float depth, vec3 wi) {
    return lookup - scale * depth * wi.xy / offsetCosine(wi.z, LIGHT_READ_MIN_COS);
}
