// Points and lines of the explorer: a position and an RGBA colour per vertex.
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;

uniform mat4 view_projection;
uniform float point_size;

out vec4 vertex_color;

void main() {
    gl_Position = view_projection * vec4(position, 1.0);
    gl_PointSize = point_size;
    vertex_color = color;
}
