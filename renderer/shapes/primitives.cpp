#include "renderer/shapes/primitives.h"

namespace wb {
namespace {

// Appends the quad centre + (+-1) u + (+-1) v with normal u x v, counter-
// clockwise seen from the side the normal points to.
void add_quad(MeshData& mesh, const Vector3f& centre, const Vector3f& u, const Vector3f& v) {
    const auto first = static_cast<uint32_t>(mesh.positions.size());
    const Normal3f n = u.cross(v);
    static constexpr float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
        mesh.positions.push_back(centre + c[0] * u + c[1] * v);
        mesh.normals.push_back(n);
        mesh.uvs.emplace_back(0.5f * (c[0] + 1), 0.5f * (c[1] + 1));
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
    mesh.triangles.push_back({first, first + 2, first + 3});
}

}  // namespace

MeshData make_rectangle() {
    MeshData mesh;
    add_quad(mesh, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    return mesh;
}

MeshData make_cube() {
    MeshData mesh;
    const Vector3f x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    add_quad(mesh, x, y, z);
    add_quad(mesh, -x, z, y);
    add_quad(mesh, y, z, x);
    add_quad(mesh, -y, x, z);
    add_quad(mesh, z, x, y);
    add_quad(mesh, -z, y, x);
    return mesh;
}

}  // namespace wb
