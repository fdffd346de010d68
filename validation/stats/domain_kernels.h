// SIMD kernels of the chi2 domains (domain_kernels.cpp, one build per
// instruction set; renderer/core/simd_isa.h). Each writes the cell
// (stats::cell_index on a res_x x res_y grid) of each of n points, -1 for a
// point outside the domain, from the domain's *_param formula: the same
// template its to_param instantiates for one lane.
#pragma once

#include "renderer/core/simd_isa.h"
#include "validation/stats/domain.h"
#include "validation/stats/hemisphere_param.h"
#include "validation/stats/latlong_param.h"
#include "validation/stats/plane_param.h"
#include "validation/stats/warped_sphere_param.h"

#include <Eigen/Core>

#include <cstddef>

// The charts (Domain::chart) of n parameters, from the domain's *_chart formula.
WB_SIMD_DECLARE(void, sphere_charts, (size_t n, const Eigen::Vector2d* params, wb::stats::Chart* out))
WB_SIMD_DECLARE(void, warped_sphere_charts,
                (size_t n, const Eigen::Vector2d* params, const wb::stats::WarpedSphereFrame& frame, wb::stats::Chart* out))
WB_SIMD_DECLARE(void, hemisphere_charts,
                (size_t n, const Eigen::Vector2d* params, const wb::stats::HemisphereChart<double>& chart, wb::stats::Chart* out))
WB_SIMD_DECLARE(void, split_sphere_charts,
                (size_t n, const Eigen::Vector2d* params, const wb::stats::HemisphereChart<double>& upper,
                 const wb::stats::HemisphereChart<double>& lower, wb::stats::Chart* out))

WB_SIMD_DECLARE(void, sphere_cells, (size_t n, const wb::stats::PointColumns& points, int res_x, int res_y, int* cells))
WB_SIMD_DECLARE(void, disk_cells, (size_t n, const wb::stats::PointColumns& points, int res_x, int res_y, int* cells))
WB_SIMD_DECLARE(void, warped_sphere_cells,
                (size_t n, const wb::stats::PointColumns& points, const wb::stats::WarpedSphereFrame& frame, int res_x,
                 int res_y, int* cells))
WB_SIMD_DECLARE(void, hemisphere_cells,
                (size_t n, const wb::stats::PointColumns& points, const wb::stats::HemisphereChart<double>& chart, int res_x,
                 int res_y, int* cells))
WB_SIMD_DECLARE(void, split_sphere_cells,
                (size_t n, const wb::stats::PointColumns& points, const wb::stats::HemisphereChart<double>& upper,
                 const wb::stats::HemisphereChart<double>& lower, int res_x, int res_y, int* cells))
WB_SIMD_DECLARE(void, plane_cells,
                (size_t n, const wb::stats::PointColumns& points, const wb::stats::PlaneFrame& frame, int res_x, int res_y,
                 int* cells))
WB_SIMD_DECLARE(void, latlong_cells,
                (size_t n, const wb::stats::PointColumns& points, const wb::stats::PiecewiseKnots& u_map,
                 const wb::stats::PiecewiseKnots& v_map, int res_x, int res_y, int* cells))
