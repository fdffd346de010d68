// Image display: image A, image B, a split of the two, or a scalar map (an
// error map or the z-test's rejection map, computed by validation/compare on
// the CPU) in false colour; tone mapping by exposure and gamma. No error is
// computed here, so what is shown is what `warpbench diff` measures.
in vec2 uv;

uniform sampler2D image_a;
uniform sampler2D image_b;
uniform sampler2D scalar_map;
// 0: A, 1: B, 2: split at split_x, 3: scalar_map in false colour.
uniform int mode;
uniform float split_x;
uniform float exposure;
uniform float gamma;
// The colormap of the scalar map (mode 3).
uniform int false_color;
uniform vec2 value_range;
// Zoom and pan: the image rectangle [offset, offset + scale] is shown.
uniform vec2 view_offset;
uniform vec2 view_scale;

out vec4 frag_color;

void main() {
    vec2 p = view_offset + uv * view_scale;
    if (any(lessThan(p, vec2(0.0))) || any(greaterThan(p, vec2(1.0)))) {
        frag_color = vec4(0.12, 0.12, 0.13, 1.0);
        return;
    }
    if (mode == 3) {
        float v = texture(scalar_map, p).r;
        float t = (v - value_range.x) / max(value_range.y - value_range.x, 1e-30);
        // NaN shows as magenta, as in the report.
        frag_color = isnan(v) ? vec4(1.0, 0.0, 1.0, 1.0) : vec4(apply_colormap(false_color, t), 1.0);
        return;
    }
    vec3 a = texture(image_a, p).rgb;
    vec3 b = texture(image_b, p).rgb;
    vec3 c = mode == 0 ? a : mode == 1 ? b : (p.x < split_x ? a : b);
    vec3 v = max(c * exp2(exposure), vec3(0.0));
    frag_color = vec4(pow(v, vec3(1.0 / gamma)), 1.0);
}
