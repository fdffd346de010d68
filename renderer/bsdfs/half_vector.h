// The half vector of a pair of directions, computed so that float round-off
// in the directions does not bias the density at grazing angles.
//
// At grazing incidence the specular pair has wi + wo ≈ 2 cos(theta_d) z with
// cos(theta_d) small, so h is the direction of a short sum of two nearly
// opposite unit vectors. A float direction is unit only to ~6e-8, and a
// fixed length error δ of wi tilts h by δ / |wi + wo| and changes the
// Jacobian 1 / (4 wo.h) by ~δ / cos^2 theta_d: at 89 degrees that is a bias
// of 1e-4 in the integral of the pdf (measured 0.99979 with the plain float
// formula for Beckmann alpha 1e-3, docs/validation.md). Normalising both
// directions and summing in double removes it; D and G stay in float.
//
// The relative eta is a double for the same reason: near index matching the
// refracted pair has |wi + eta wo| ~ |eta - 1|, so a rounding of eta by
// 6e-8 (a float 1/eta, as f(wo, wi) needs) tilts h by 6e-8 / |eta - 1|,
// 6e-6 rad at eta 1.01, which moves D of an alpha-1e-3 lobe by 0.2 % and
// broke the reciprocity of eval there.
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/simd.h"

namespace wb {

struct HalfVector {
    Vector3f h = Vector3f::Zero();  // unit, on the +z side; zero when degenerate
    float wi_h = 0, wo_h = 0;       // cosines of the unit directions with h
    // wi.h + eta wo.h = |wi + eta wo| up to sign, free of cancellation.
    float projected_sum = 0;

    bool valid() const { return h.z() > 0.0f; }
};

namespace formula {

// HalfVector over the lane type D (double, or a batch of doubles): h and the
// cosines, with `valid` false (and everything 0) where wi + eta wo vanishes.
template <class D>
struct HalfVectorLanes {
    simd::Vec3<D> h;
    D wi_h, wo_h, projected_sum;
};

// v / |v| as v * (1 / |v|) (v unchanged when |v| = 0): one division, not
// three. The double result is within an ulp of the quotient's, which the
// float h and cosines made from it almost never see (a float rounding moves
// once in ~1e8 values); the divisions were a fifth of a GGX chi2 test.
template <class D>
simd::Vec3<D> unit_by_reciprocal(const simd::Vec3<D>& v) {
    const D n2 = simd::squared_norm(v);
    return simd::select(n2 > D(0.0), v * (D(1.0) / simd::sqrt(simd::select(n2 > D(0.0), n2, D(1.0)))), v);
}

// Walter et al. 2007, eq. 16 in double: the directions normalised, then
// h = +-(a + eta b) / |a + eta b| on the +z side.
template <class D>
HalfVectorLanes<D> half_vector(const simd::Vec3<D>& wi, const simd::Vec3<D>& wo, const D& eta) {
    const simd::Vec3<D> a = unit_by_reciprocal(wi), b = unit_by_reciprocal(wo);
    const simd::Vec3<D> sum = a + eta * b;
    const D norm = simd::sqrt(simd::squared_norm(sum));
    const auto valid = norm > D(0.0) && norm < D(std::numeric_limits<double>::infinity());
    const simd::Vec3<D> h = simd::select(sum.z < D(0.0), -sum, sum) * (D(1.0) / norm);
    const D wi_h = simd::dot(a, h), wo_h = simd::dot(b, h);
    const D zero(0.0);
    return {simd::select(valid, h, simd::Vec3<D>{zero, zero, zero}), simd::select(valid, wi_h, zero),
            simd::select(valid, wo_h, zero), simd::select(valid, wi_h + eta * wo_h, zero)};
}

}  // namespace formula

// Walter et al. 2007, eq. 16: h ∝ wi + eta wo (eta = 1: reflection), flipped
// to the +z side, with the cosines, from the normalised directions in double.
HalfVector half_vector(const Vector3f& wi, const Vector3f& wo, double eta = 1.0);

// The cosines of the normalised wi and wo with a given unit h, in double.
HalfVector with_half_vector(const Vector3f& wi, const Vector3f& wo, const Vector3f& h, double eta = 1.0);

}  // namespace wb
