// Triangle meshes (OBJ files, and Mitsuba's rectangle and cube).
#pragma once

#include "renderer/shapes/shape.h"

#include <array>
#include <vector>

namespace wb {

// Indexed triangles in object space, as read from a file or generated.
struct MeshData {
    std::vector<Point3f> positions;
    std::vector<Normal3f> normals;  // empty, or one per position
    std::vector<Point2f> uvs;       // empty, or one per position
    std::vector<std::array<uint32_t, 3>> triangles;
};

struct MeshOptions {
    Transform to_world;
    bool flip_normals = false;
    bool face_normals = false;  // ignore vertex normals: flat shading
};

// Not final: the emitter bug zoo derives a mesh with a wrong triangle choice.
class TriangleMesh : public Shape {
public:
    // Transforms `data` to world space; rejects NaN or infinite vertices,
    // out-of-range indices and meshes without any area, naming `where`.
    TriangleMesh(MeshData data, const MeshOptions& options, std::string name, const SourceLocation& where);

    BoundingBox3f bbox() const override { return bbox_; }
    float area() const override { return total_area_; }
    PositionSample sample_position(const Point2f& u) const override;
    RTCGeometry create_embree_geometry(RTCDevice device) const override;
    void fill_intersection(const Ray3f& ray, float t, uint32_t prim, const Point2f& barycentric,
                           Intersection& its) const override;
    std::string to_string() const override;

    std::size_t triangle_count() const { return data_.triangles.size(); }
    std::size_t vertex_count() const { return data_.positions.size(); }
    bool has_vertex_normals() const { return !data_.normals.empty(); }
    const MeshData& data() const { return data_; }
    float triangle_area(std::size_t i) const;
    // Cumulative triangle areas normalised to 1 (the last entry is 1).
    const std::vector<float>& area_cdf() const { return area_cdf_; }
    // The cdf below triangle i (0 for the first).
    float cdf_below(uint32_t i) const { return i == 0 ? 0.0f : area_cdf_[i - 1]; }
    // The triangle whose interval [cdf_below(i), area_cdf()[i]) holds u (the
    // last for u >= 1).
    uint32_t triangle_of(float u) const;
    // The density of sample_position per unit area, 1 / area().
    float area_density() const { return 1.0f / total_area_; }
    // One unit normal per triangle (flipped if asked): a hit's geometric normal.
    const std::vector<Normal3f>& face_normals() const { return face_normals_; }

private:
    Normal3f face_normal(uint32_t prim) const { return face_normals_[prim]; }
    bool vertex_normals_are_flat() const;
    // Vertex attributes at barycentric (b1, b2) of triangle `prim`.
    Normal3f shading_normal(uint32_t prim, float b1, float b2) const;

    MeshData data_;
    bool flip_normals_;
    std::string name_;
    BoundingBox3f bbox_;
    float total_area_ = 0.0f;
    std::vector<float> area_cdf_;
    // Unit face normals (world space, flipped if asked), computed once:
    // every hit needs one.
    std::vector<Normal3f> face_normals_;
};

}  // namespace wb
