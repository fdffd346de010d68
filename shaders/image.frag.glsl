// Image comparison: shows image A, image B, a split of the two or an error
// metric between them; tone mapping (exposure, gamma) or false colour.
in vec2 uv;

uniform sampler2D image_a;
uniform sampler2D image_b;
// 0: A, 1: B, 2: split at split_x, 3: error metric.
uniform int mode;
uniform float split_x;
// 0: E = b - a, 1: AE, 2: SE, 3: RAE, 4: RSE (relative to the reference a).
uniform int metric;
uniform float exposure;
uniform float gamma;
// < 0: tone-mapped colour; otherwise the colormap used for false colour.
uniform int false_color;
uniform vec2 value_range;
// Zoom and pan: the image rectangle [offset, offset + scale] is shown.
uniform vec2 view_offset;
uniform vec2 view_scale;

out vec4 frag_color;

float lum(vec3 c) { return dot(c, vec3(0.212671, 0.715160, 0.072169)); }

vec3 error_of(vec3 a, vec3 b) {
    vec3 e = b - a;
    if (metric == 1) return abs(e);
    if (metric == 2) return e * e;
    if (metric == 3) return abs(e) / (abs(a) + 0.01);
    if (metric == 4) return e * e / (a * a + 0.01);
    return e;
}

void main() {
    vec2 p = view_offset + uv * view_scale;
    if (any(lessThan(p, vec2(0.0))) || any(greaterThan(p, vec2(1.0)))) {
        frag_color = vec4(0.12, 0.12, 0.13, 1.0);
        return;
    }
    vec3 a = texture(image_a, p).rgb;
    vec3 b = texture(image_b, p).rgb;
    vec3 c = mode == 0 ? a : mode == 1 ? b : mode == 2 ? (p.x < split_x ? a : b) : error_of(a, b);
    if (false_color >= 0) {
        float t = (lum(c) - value_range.x) / max(value_range.y - value_range.x, 1e-30);
        frag_color = vec4(apply_colormap(false_color, t), 1.0);
    } else {
        vec3 v = max(c * exp2(exposure), vec3(0.0));
        frag_color = vec4(pow(v, vec3(1.0 / gamma)), 1.0);
    }
}
