// The light read (docs/conventions.md, "The light read"; model/light_read.h): the decoder's
// second pyramid lookup, on the shadow ray of the visible point, u_L = u' - s r ωi.xy / max(ωi.z, c)
// with r the offset network's last depth (0 where the offset is off: u_L = u').
vec2 lightReadUv(vec2 lookup, float depth, vec3 wi) {
    return lookup - LIGHT_READ_SCALE * depth * wi.xy / offsetCosine(wi.z, LIGHT_READ_MIN_COS);
}
