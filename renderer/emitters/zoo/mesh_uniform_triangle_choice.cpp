// A mesh light that picks its triangles uniformly, while its density (the
// inherited Shape::pdf_position, 1 / total area) assumes the choice in
// proportion to area.
#include "renderer/emitters/zoo/zoo.h"

#include <algorithm>

namespace wb::emitter_zoo {
namespace {

class MeshUniformTriangleChoice : public TriangleMesh {
public:
    using TriangleMesh::TriangleMesh;

    PositionSample sample_position(const Point2f& u) const override {
        // BUG: triangle i with probability 1 / n instead of area_i / area.
        // The variate is moved into triangle i's interval of the area cdf,
        // so that the correct sampler then picks i and samples inside it.
        const std::vector<float>& cdf = area_cdf();
        const size_t n = cdf.size();
        const size_t prim = std::min(static_cast<size_t>(u.x() * float(n)), n - 1);
        const float lo = prim == 0 ? 0.0f : cdf[prim - 1];
        const float within = std::clamp(u.x() * float(n) - float(prim), 0.0f, OneMinusEpsilon);
        return TriangleMesh::sample_position(Point2f(lo + within * (cdf[prim] - lo), u.y()));
    }
};

}  // namespace

Entry mesh_uniform_triangle_choice() {
    return {"mesh_uniform_triangle_choice", "mesh",
            "the mesh light picks its triangles uniformly but reports the area-weighted pdf 1 / total area",
            "emitter_chi2",
            [](MeshData data, const MeshOptions& options) -> std::unique_ptr<TriangleMesh> {
                return std::make_unique<MeshUniformTriangleChoice>(std::move(data), options, "zoo/mesh_uniform_triangle_choice",
                                                                   SourceLocation{});
            },
            &correct_area_emitter};
}

}  // namespace wb::emitter_zoo
