// The direction from a reference point toward a point sampled on a surface
// by area, and its density per unit solid angle (Veach 1997, eq. 8.10:
// d^2 / |cos theta_light| times the area density), written once over the
// lane type F (renderer/core/simd.h): shape_sampling.cpp calls it with
// F = float, mesh_area_kernels.cpp with the batch of each instruction set.
#pragma once

#include "renderer/core/simd.h"

namespace wb::area_direction {

using simd::Vec3;

// Area density -> solid-angle density at the reference point, for the unit
// direction wi reaching the surface (normal n) at the given distance; 0
// edge-on or at distance 0. Computed as (pdf_area d) d / |n . wi|, the
// order of the scalar code.
template <class F>
F solid_angle_density(const F& pdf_area, const F& distance, const Vec3<F>& n, const Vec3<F>& wi) {
    const F cos_light = simd::abs(simd::dot(n, wi));
    const auto seen = !(cos_light <= F(0.0f)) && distance > F(0.0f);
    return simd::select(seen, pdf_area * distance * distance / simd::select(seen, cos_light, F(1.0f)), F(0.0f));
}

template <class F>
struct Direction {
    Vec3<F> wi;  // unit, from ref toward p (meaningless at distance 0)
    F distance, pdf;
};

// From ref toward the point p (normal n) drawn with area density pdf_area.
template <class F>
Direction<F> toward(const Vec3<F>& ref, const Vec3<F>& p, const Vec3<F>& n, const F& pdf_area) {
    const Vec3<F> to_light = p - ref;
    Direction<F> out;
    out.distance = simd::sqrt(simd::squared_norm(to_light));
    const F safe_distance = simd::select(out.distance > F(0.0f), out.distance, F(1.0f));
    out.wi = to_light / safe_distance;
    out.pdf = solid_angle_density(pdf_area, out.distance, n, out.wi);
    return out;
}

}  // namespace wb::area_direction
