// A full-viewport quad from gl_VertexID (draw 4 vertices as a triangle strip,
// no buffer). uv runs from (0,0) at the top left to (1,1) at the bottom right.
out vec2 uv;

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    uv = vec2(corner.x, 1.0 - corner.y);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
