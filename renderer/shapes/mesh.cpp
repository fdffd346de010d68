#include "renderer/shapes/mesh.h"

#include "renderer/core/one_lane.h"
#include "renderer/shapes/mesh_area_formulas.h"
#include "renderer/warps/warp_formulas.h"

#include <algorithm>

namespace wb {
namespace {

// A vertex attribute (position, normal) at barycentric (b1, b2) of a triangle.
Vector3f interpolate(const std::vector<Vector3f>& values, const std::array<uint32_t, 3>& tri, float b1, float b2) {
    using simd::one_lane;
    return simd::eigen_vector(mesh_area::interpolate(one_lane(values[tri[0]]), one_lane(values[tri[1]]), one_lane(values[tri[2]]), b1, b2));
}

void validate(const MeshData& data, const std::string& name, const SourceLocation& where) {
    auto fail = [&](const std::string& what) { throw InputError(where.file, where.line, fmt::format("mesh '{}': {}", name, what)); };
    if (data.triangles.empty()) fail("has no triangles: expected at least one face");
    for (std::size_t i = 0; i < data.positions.size(); ++i)
        if (!data.positions[i].allFinite()) fail(fmt::format("vertex {} is not finite (NaN or infinite coordinates)", i));
    for (const auto& tri : data.triangles)
        for (uint32_t index : tri)
            if (index >= data.positions.size()) fail(fmt::format("a face refers to vertex {} of {}", index, data.positions.size()));
    if (!data.normals.empty() && data.normals.size() != data.positions.size()) fail("needs one normal per vertex");
    if (!data.uvs.empty() && data.uvs.size() != data.positions.size()) fail("needs one uv per vertex");
}

}  // namespace

TriangleMesh::TriangleMesh(MeshData data, const MeshOptions& options, std::string name, const SourceLocation& where)
    : data_(std::move(data)), flip_normals_(options.flip_normals), name_(std::move(name)) {
    validate(data_, name_, where);
    if (options.face_normals) data_.normals.clear();
    for (Point3f& p : data_.positions) {
        p = options.to_world.apply_point(p);
        bbox_.expand_by(p);
    }
    for (Normal3f& n : data_.normals) {
        n = options.to_world.apply_normal(n);
        const float length = n.norm();
        // A zero normal in the file: fall back on flat shading.
        if (!(length > 0.0f) || !n.allFinite()) {
            warn("{}:{}: mesh '{}' has zero or invalid vertex normals; using face normals", where.file, where.line, name_);
            data_.normals.clear();
            break;
        }
        n /= length;
    }

    face_normals_.reserve(data_.triangles.size());
    for (const auto& tri : data_.triangles) {
        const auto& p = data_.positions;
        const Normal3f n = (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]).normalized();
        face_normals_.push_back(flip_normals_ ? Normal3f(-n) : n);
    }
    // Vertex normals that all equal their face's normal (to 1e-6 in cosine,
    // float round-off) shade like flat triangles: dropping them saves every
    // hit the interpolation (7 % of a cbox render, whose walls are written
    // with one normal per face).
    if (!data_.normals.empty() && vertex_normals_are_flat()) data_.normals.clear();

    area_cdf_.reserve(data_.triangles.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < data_.triangles.size(); ++i) {
        sum += triangle_area(i);
        area_cdf_.push_back(static_cast<float>(sum));
    }
    total_area_ = static_cast<float>(sum);
    if (!(total_area_ > 0.0f) || !std::isfinite(total_area_))
        throw InputError(where.file, where.line, fmt::format("mesh '{}' has no surface area: every triangle is degenerate", name_));
    for (float& c : area_cdf_) c = static_cast<float>(c / sum);
    area_cdf_.back() = 1.0f;
}

float TriangleMesh::triangle_area(std::size_t i) const {
    const auto& tri = data_.triangles[i];
    const auto& p = data_.positions;
    return 0.5f * (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]).norm();
}


bool TriangleMesh::vertex_normals_are_flat() const {
    for (std::size_t i = 0; i < data_.triangles.size(); ++i) {
        const Normal3f face = flip_normals_ ? Normal3f(-face_normals_[i]) : face_normals_[i];
        for (uint32_t v : data_.triangles[i])
            if (data_.normals[v].dot(face) < 1.0f - 1e-6f) return false;
    }
    return true;
}

Normal3f TriangleMesh::shading_normal(uint32_t prim, float b1, float b2) const {
    if (data_.normals.empty()) return face_normal(prim);
    const Normal3f n = interpolate(data_.normals, data_.triangles[prim], b1, b2).normalized();
    return flip_normals_ ? Normal3f(-n) : n;
}

// upper_bound's index: the first entry above u. In a short cdf, counted
// without branches as the entries that are not (the cdf is sorted, so they
// come first; a NaN u counts all, as upper_bound returns the end): the
// binary search's unpredictable branches were a sixth of a cube light's
// chi2 test.
uint32_t TriangleMesh::triangle_of(float u) const {
    if (area_cdf_.size() <= mesh_area::ShortCdf)
        return static_cast<uint32_t>(mesh_area::short_cdf_triangle(u, area_cdf_.data(), area_cdf_.size()));
    const size_t above = size_t(std::upper_bound(area_cdf_.begin(), area_cdf_.end(), u) - area_cdf_.begin());
    return static_cast<uint32_t>(std::min(above, area_cdf_.size() - 1));
}

PositionSample TriangleMesh::sample_position(const Point2f& u) const {
    // Pick a triangle with probability proportional to its area, then reuse
    // the rescaled variate inside it (the one-lane case of mesh_area_formulas.h).
    const uint32_t prim = triangle_of(u.x());
    const float u1 = mesh_area::rescaled(u.x(), cdf_below(prim), area_cdf_[prim]);
    const simd::Vec2<float> b = warp::formula::square_to_uniform_triangle(simd::Vec2<float>{u1, u.y()});
    PositionSample s;
    s.p = interpolate(data_.positions, data_.triangles[prim], b.x, b.y);
    s.n = shading_normal(prim, b.x, b.y);
    s.pdf = area_density();
    return s;
}

RTCGeometry TriangleMesh::create_embree_geometry(RTCDevice device) const {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), data_.positions.size()));
    for (std::size_t i = 0; i < data_.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) vertices[3 * i + k] = data_.positions[i][k];
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), data_.triangles.size()));
    for (std::size_t i = 0; i < data_.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) indices[3 * i + k] = data_.triangles[i][k];
    rtcCommitGeometry(geometry);
    return geometry;
}

void TriangleMesh::fill_intersection(const Ray3f&, float t, uint32_t prim, const Point2f& barycentric,
                                     Intersection& its) const {
    const float b1 = barycentric.x(), b2 = barycentric.y();
    // Interpolating the vertices is more accurate than o + t d.
    its.t = t;
    its.p = interpolate(data_.positions, data_.triangles[prim], b1, b2);
    its.geometric = Frame(face_normal(prim));
    // Flat shading (or vertex normals that agree with the face): one frame.
    const Normal3f n = shading_normal(prim, b1, b2);
    its.shading = n == its.geometric.n ? its.geometric : Frame(n);
    its.shape = this;
}

std::string TriangleMesh::to_string() const {
    return fmt::format("TriangleMesh['{}', {} triangles, {} vertices, area {}{}]", name_, triangle_count(),
                       vertex_count(), total_area_, has_vertex_normals() ? ", vertex normals" : "");
}

}  // namespace wb
