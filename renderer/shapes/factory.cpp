#include "renderer/shapes/factory.h"

#include "renderer/shapes/obj.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"

#include <filesystem>

namespace wb {
namespace {

MeshOptions mesh_options(const SceneNode& node) {
    MeshOptions options;
    options.to_world = node.props.get_transform("to_world", Transform());
    options.flip_normals = node.props.get_bool("flip_normals", false);
    return options;
}

std::unique_ptr<Shape> create_obj(const SceneNode& node) {
    const std::string filename = node.props.get_string("filename");
    const std::string path = resolve_relative_path(node, filename);
    MeshOptions options = mesh_options(node);
    options.face_normals = node.props.get_bool("face_normals", false);
    return std::make_unique<TriangleMesh>(load_obj(path, node.props.location_of("filename")), options,
                                          std::filesystem::path(filename).filename().string(), node.location());
}

std::unique_ptr<Shape> create_sphere(const SceneNode& node) {
    const Point3f center = node.props.get_vector("center", Point3f(0, 0, 0));
    if (!center.allFinite()) node.props.fail("center", "the sphere's center must be finite");
    const float radius = node.props.get_float("radius", 1.0f);
    if (!(radius > 0.0f) || !std::isfinite(radius))
        node.props.fail("radius", fmt::format("sphere radius {} is invalid: expected a positive finite number", radius));
    // As in Mitsuba, to_world applies after placing the unit sphere at center
    // with the given radius; it may move, rotate and scale uniformly.
    const Transform to_world = Transform::scale(Vector3f::Constant(radius))
                                   .then(Transform::translate(center))
                                   .then(node.props.get_transform("to_world", Transform()));
    const Matrix3f linear = to_world.matrix().topLeftCorner<3, 3>();
    const float world_radius = linear.col(0).norm();
    const Matrix3f gram = linear.transpose() * linear;
    if (!gram.isApprox(sqr(world_radius) * Matrix3f::Identity(), 1e-4f) || !(world_radius > 0.0f))
        node.props.fail("to_world", "a sphere's to_world may only translate, rotate and scale uniformly");
    return std::make_unique<Sphere>(to_world.apply_point(Point3f(0, 0, 0)), world_radius,
                                    node.props.get_bool("flip_normals", false));
}

}  // namespace

std::string resolve_relative_path(const SceneNode& node, const std::string& filename) {
    const std::filesystem::path path(filename);
    if (path.is_absolute() || node.location().file.empty()) return filename;
    return (std::filesystem::path(node.location().file).parent_path() / path).string();
}

std::unique_ptr<Shape> create_shape(const SceneNode& node) {
    if (node.type == "obj") return create_obj(node);
    if (node.type == "sphere") return create_sphere(node);
    if (node.type == "rectangle")
        return std::make_unique<TriangleMesh>(make_rectangle(), mesh_options(node), "rectangle", node.location());
    if (node.type == "cube")
        return std::make_unique<TriangleMesh>(make_cube(), mesh_options(node), "cube", node.location());
    node.fail(fmt::format("unknown shape type '{}': expected obj, rectangle, cube or sphere", node.type));
}

}  // namespace wb
