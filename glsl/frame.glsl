// Local shading frame from the interpolated normal and tangent (model/frame.h mirrors it):
// Gram-Schmidt, with any perpendicular when the tangent is parallel to the normal or zero.
struct Frame { vec3 x; vec3 y; vec3 z; };

Frame tangentFrame(vec3 normal, vec3 tangent) {
    vec3 n = normalize(normal);
    vec3 t = tangent - n * dot(n, tangent);
    if (dot(t, t) < 1e-12) {
        vec3 axis = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
        t = axis - n * dot(n, axis);
    }
    t = normalize(t);
    return Frame(t, cross(n, t), n);
}

vec3 toLocal(Frame f, vec3 w) { return vec3(dot(w, f.x), dot(w, f.y), dot(w, f.z)); }
