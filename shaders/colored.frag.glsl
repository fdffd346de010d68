// Round points (when round_points is set) or plain lines.
in vec4 vertex_color;

uniform int round_points;

out vec4 frag_color;

void main() {
    if (round_points != 0) {
        vec2 d = gl_PointCoord * 2.0 - 1.0;
        if (dot(d, d) > 1.0) discard;
    }
    frag_color = vertex_color;
}
