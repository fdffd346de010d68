// A scalar field (R32F texture, one texel per histogram cell) through a
// colormap. value_range maps a value to [0,1]; with show_ramp the field is
// replaced by a vertical ramp, which draws the colour bar of the same map.
in vec2 uv;

uniform sampler2D values;
uniform vec2 value_range;
uniform int colormap;
uniform int show_ramp;

out vec4 frag_color;

void main() {
    float t;
    if (show_ramp != 0) {
        t = 1.0 - uv.y;
    } else {
        float v = texture(values, uv).r;
        t = (v - value_range.x) / max(value_range.y - value_range.x, 1e-30);
    }
    frag_color = vec4(apply_colormap(colormap, t), 1.0);
}
