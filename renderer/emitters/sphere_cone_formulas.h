// Sampling a sphere light within the cone it subtends (shape_sampling.cpp),
// written once over the lane type F (renderer/core/simd.h):
// shape_sampling.cpp calls it with F = float (the renderer's one sample),
// sphere_cone_kernels.cpp with the batch of each instruction set (the
// checks' batches of queries from one reference point).
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/simd.h"

namespace wb::sphere_cone {

using simd::Vec2;
using simd::Vec3;

// Everything but the variate: the cone from `ref` toward the sphere
// (centre, radius), its frame (s, t, axis: Frame(axis)), the distance to
// the centre and 1 - cos(theta_max), computed as sin^2 / (1 + cos) so that
// tiny, distant spheres keep their precision.
struct Cone {
    Vec3<float> ref, center, s, t, axis;
    float center_distance, radius, one_minus_cos_max;
    bool flip_normals;
};

// The sampled direction, the point on the sphere, its normal and distance.
template <class F>
struct Sample {
    Vec3<F> wi, p, n;
    F distance;
};

template <class F>
Vec3<F> lanes_of(const Vec3<float>& v) {
    return {F(v.x), F(v.y), F(v.z)};
}

// Frame::to_world: s x + t y + n z, summed per coordinate left to right as
// Eigen's expression does.
template <class F>
Vec3<F> to_world(const Cone& c, const Vec3<F>& v) {
    const Vec3<F> s = lanes_of<F>(c.s), t = lanes_of<F>(c.t), n = lanes_of<F>(c.axis);
    return {s.x * v.x + t.x * v.y + n.x * v.z, s.y * v.x + t.y * v.y + n.y * v.z, s.z * v.x + t.z * v.y + n.z * v.z};
}

// A uniform direction in the cone (pbrt-v3, sec. 14.2.2: 1 - cos theta =
// u_x (1 - cos theta_max), phi = 2 pi u_y), then the nearer root of
// |ref + t wi - c|^2 = r^2, t = d cos theta - sqrt(r^2 - (d sin theta)^2),
// and that point projected back onto the surface (the projection moves it
// by a rounding error only: t stays its distance).
template <class F>
Sample<F> sample(const Cone& c, const Vec2<F>& u) {
    const F h = u.x * F(c.one_minus_cos_max);  // 1 - cos(theta)
    const F cos_theta = F(1.0f) - h;
    const F sin_theta = simd::safe_sqrt(h * (F(2.0f) - h));
    const F phi = F(2.0f * Pi) * u.y;
    Sample<F> out;
    out.wi = to_world(c, Vec3<F>{sin_theta * simd::cos(phi), sin_theta * simd::sin(phi), cos_theta});
    const F along = F(c.center_distance) * cos_theta;
    const F off_axis = F(c.center_distance) * sin_theta;
    const F t = along - simd::safe_sqrt(F(c.radius * c.radius) - off_axis * off_axis);
    const Vec3<F> radial = (lanes_of<F>(c.ref) + t * out.wi) - lanes_of<F>(c.center);
    const Vec3<F> outward = radial * (F(1.0f) / simd::sqrt(simd::squared_norm(radial)));
    out.p = lanes_of<F>(c.center) + F(c.radius) * outward;
    out.n = c.flip_normals ? -outward : outward;
    out.distance = t;
    return out;
}

}  // namespace wb::sphere_cone
