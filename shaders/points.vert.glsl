// Explorer samples: a position and a scalar in [0,1] mapped through the
// colormap (sample index, sample weight or BSDF value).
layout(location = 0) in vec3 position;
layout(location = 1) in float value;

uniform mat4 view_projection;
uniform float point_size;
uniform int colormap;

out vec4 vertex_color;

void main() {
    gl_Position = view_projection * vec4(position, 1.0);
    gl_PointSize = point_size;
    vertex_color = vec4(apply_colormap(colormap, value), 1.0);
}
