// SIMD kernels of a triangle mesh's area sampling toward one reference point
// (mesh_area_kernels.cpp, one build per instruction set;
// renderer/core/simd_isa.h).
#pragma once

#include "renderer/core/simd_isa.h"
#include "renderer/emitters/emitter.h"

#include <array>
#include <cstddef>
#include <cstdint>

namespace wb::mesh_area {

// What the kernels read of a flat-shaded TriangleMesh.
struct MeshArrays {
    const float* cdf;                            // TriangleMesh::area_cdf
    const std::array<uint32_t, 3>* triangles;    // vertex indices
    const Point3f* positions;                    // world space
    const Normal3f* face_normals;                // one per triangle
    size_t triangle_count;                       // entries of cdf
    float area_density;                          // 1 / area
};

}  // namespace wb::mesh_area

// q[i].distance, and where it is positive q[i].wi, p and n, and pdf[i]: the
// sample ShapeDirectionSampler::sample draws from u[i] in triangle prim[i]
// (TriangleMesh::triangle_of(u[i].x)), every query's ref being q[0].ref;
// prim null: found in the kernel (a cdf of at most mesh_area::ShortCdf
// entries).
WB_SIMD_DECLARE(void, mesh_area_samples_n,
                (size_t n, const wb::mesh_area::MeshArrays& mesh, const wb::Point2f* u, const uint32_t* prim,
                 wb::EmitterQuery* q, float* pdf))
