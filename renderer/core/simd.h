// The lane type of the formulas that run both one at a time (the renderer)
// and in SIMD batches (the checks' million-sample tests).
//
// A formula is written once, as a template over a float type F that is
// either `float` / `double` (one lane) or an xsimd batch (4, 8 or 16 lanes,
// docs/performance.md "SIMD"). Everything a formula needs is here, spelled
// the same for both: arithmetic and comparisons are the operators, branches
// are `select(mask, a, b)` (both sides are computed, the mask picks), and
// the functions below. For one lane every function is the std:: one, so the
// renderer's numbers are what they were before the batches existed; in a
// batch the transcendental functions are xsimd's polynomial ones, which
// differ from glibc's in the last bits (measured in docs/performance.md).
// +, -, *, / and sqrt are IEEE-exact in both, and the per-ISA kernels are
// compiled with -ffp-contract=off so that no a*b+c turns into an FMA.
#pragma once

#include <xsimd/xsimd.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

namespace wb::simd {

// ---- masks and branches -----------------------------------------------------

inline float select(bool m, float a, float b) { return m ? a : b; }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline int select(bool m, int a, int b) { return m ? a : b; }
using xsimd::select;

inline bool any(bool m) { return m; }
inline bool all(bool m) { return m; }
using xsimd::all;
using xsimd::any;

// ---- functions: std:: for one lane, xsimd for a batch ----------------------

using xsimd::abs;
using xsimd::acos;
using xsimd::atan2;
using xsimd::cbrt;
using xsimd::cos;
// floor of a batch: SSE2's goes through an integer conversion, undefined for
// NaN and huge lanes (UBSan): kernels give it finite values.
using xsimd::floor;
using xsimd::hypot;
using xsimd::log;
using xsimd::log1p;
using xsimd::sin;
using xsimd::sqrt;

// exp, expm1 and erfc (which calls exp): std:: for one lane; for a batch xsimd's, whose range
// reduction converts x / ln 2 to an integer, undefined behaviour for +-inf
// and NaN (UBSan reports it; the x86 instruction gives the right result
// anyway). The batch forms get finite arguments with the same results
// (x < -1000: exp 0, expm1 -1; x > 1000: inf) and NaN is passed through.
inline float exp(float x) { return std::exp(x); }
inline double exp(double x) { return std::exp(x); }
inline float erfc(float x) { return std::erfc(x); }
inline double erfc(double x) { return std::erfc(x); }
inline float expm1(float x) { return std::expm1(x); }
inline double expm1(double x) { return std::expm1(x); }

namespace detail {
template <class T, class A, class F>
xsimd::batch<T, A> with_finite_argument(const xsimd::batch<T, A>& x, F f) {
    using B = xsimd::batch<T, A>;
    const auto nan = x != x;
    const B finite = xsimd::select(nan, B(T(0)), xsimd::max(xsimd::min(x, B(T(1000))), B(T(-1000))));
    return xsimd::select(nan, x, f(finite));
}
}  // namespace detail

template <class T, class A>
xsimd::batch<T, A> exp(const xsimd::batch<T, A>& x) {
    return detail::with_finite_argument(x, [](const xsimd::batch<T, A>& v) { return xsimd::exp(v); });
}
// erfc(+-1000) is erfc(+-inf) (0 and 2) in float and double.
template <class T, class A>
xsimd::batch<T, A> erfc(const xsimd::batch<T, A>& x) {
    return detail::with_finite_argument(x, [](const xsimd::batch<T, A>& v) { return xsimd::erfc(v); });
}
template <class T, class A>
xsimd::batch<T, A> expm1(const xsimd::batch<T, A>& x) {
    return detail::with_finite_argument(x, [](const xsimd::batch<T, A>& v) { return xsimd::expm1(v); });
}

// std::nextafter. For a batch: xsimd 8.1's steps the bits up toward larger
// y and down otherwise, the wrong way for negative numbers, and to NaN from
// +0 downward; here the bits step away from zero or toward it by the sign
// of x, from zero to the smallest denormal of y's side, and x == y or a NaN
// give what std::nextafter gives (y, NaN).
inline float nextafter(float x, float y) { return std::nextafter(x, y); }
template <class A>
xsimd::batch<float, A> nextafter(const xsimd::batch<float, A>& x, const xsimd::batch<float, A>& y) {
    using B = xsimd::batch<float, A>;
    using Bits = xsimd::batch<int32_t, A>;
    const Bits bits = xsimd::bitwise_cast<Bits>(x);
    const B away = xsimd::bitwise_cast<B>(bits + Bits(1)), toward_zero = xsimd::bitwise_cast<B>(bits - Bits(1));
    const auto up = y > x;
    const B stepped = xsimd::select(x > B(0.0f), xsimd::select(up, away, toward_zero), xsimd::select(up, toward_zero, away));
    const B denormal(std::numeric_limits<float>::denorm_min());
    const B from_zero = xsimd::select(x == B(0.0f), xsimd::select(up, denormal, -denormal), stepped);
    return xsimd::select(x != x || y != y, x + y, xsimd::select(x == y, y, from_zero));
}

// std::min / std::max exactly (NaN and signed-zero behaviour included):
// min(a, b) = b < a ? b : a, max(a, b) = a < b ? b : a.
template <class F>
F min(const F& a, const F& b) {
    return select(b < a, b, a);
}
template <class F>
F max(const F& a, const F& b) {
    return select(a < b, b, a);
}
template <class F>
F clamp(const F& x, const F& lo, const F& hi) {
    // Qualified: unqualified, argument-dependent lookup picks xsimd::min and
    // max for a batch (more specialised), whose max(NaN, lo) is lo.
    return simd::min(simd::max(x, lo), hi);  // std::clamp for lo <= hi and non-NaN x
}
// The scalar type of a lane type (float for batch<float, A>).
template <class F>
struct scalar_of {
    using type = F;
};
template <class T, class A>
struct scalar_of<xsimd::batch<T, A>> {
    using type = T;
};
template <class F>
using Scalar = typename scalar_of<F>::type;

template <class F>
inline constexpr size_t lanes = 1;
template <class T, class A>
inline constexpr size_t lanes<xsimd::batch<T, A>> = xsimd::batch<T, A>::size;

// ---- small vectors of lanes -------------------------------------------------

template <class F>
struct Vec2 {
    F x, y;
};

template <class F>
struct Vec3 {
    F x, y, z;
};

template <class F>
Vec3<F> operator+(const Vec3<F>& a, const Vec3<F>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class F>
Vec3<F> operator-(const Vec3<F>& a, const Vec3<F>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class F>
Vec3<F> operator-(const Vec3<F>& a) {
    return {-a.x, -a.y, -a.z};
}
template <class F>
Vec3<F> operator*(const F& s, const Vec3<F>& a) {
    return {s * a.x, s * a.y, s * a.z};
}
template <class F>
Vec3<F> operator*(const Vec3<F>& a, const F& s) {
    return {a.x * s, a.y * s, a.z * s};
}
template <class F>
Vec3<F> operator/(const Vec3<F>& a, const F& s) {
    return {a.x / s, a.y / s, a.z / s};
}
template <class F>
Vec3<F> select(const decltype(F() < F())& m, const Vec3<F>& a, const Vec3<F>& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// Eigen's order of the three products, so that the one-lane case gives the
// bits Eigen's dot() and squaredNorm() gave: its unrolled reduction sums
// x + (y + z) for Vector3f and, vectorised in pairs, (x + y) + z for
// Vector3d (measured on 10^6 random pairs: each other order differs in 55 %).
template <class F>
F dot(const Vec3<F>& a, const Vec3<F>& b) {
    if constexpr (std::is_same_v<Scalar<F>, double>) return (a.x * b.x + a.y * b.y) + a.z * b.z;
    else return a.x * b.x + (a.y * b.y + a.z * b.z);
}
template <class F>
F squared_norm(const Vec3<F>& a) {
    return dot(a, a);
}
template <class F>
Vec3<F> cross(const Vec3<F>& a, const Vec3<F>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// Eigen's normalized(): v / sqrt(|v|^2) where |v|^2 > 0, else v unchanged.
template <class F>
Vec3<F> normalized(const Vec3<F>& v) {
    const F n2 = squared_norm(v);
    const Vec3<F> unit = v / sqrt(select(n2 > F(0), n2, F(1)));
    return select(n2 > F(0), unit, v);
}
// sqrt that treats tiny negative round-off as zero (math.h's safe_sqrt).
template <class F>
F safe_sqrt(const F& x) {
    return simd::sqrt(simd::max(x, F(0)));  // qualified: see clamp
}

// ---- float lanes through a formula in double ---------------------------------

// fn(double(a), double(b), ...) rounded back to float lanes, for the parts
// of a float formula that the scalar code computes in double (Beckmann's
// erfc, Fresnel, the half vector). fn is a generic lambda over the double
// lane type; it returns one value or a std::array of them. One lane: the
// scalar code's own promotions and roundings. A batch of N floats: N / 2
// doubles at a time (the lanes of a double vector of the same width; that
// overload is in simd_target.h, for the kernels).
namespace detail {
template <class R>
struct is_array : std::false_type {};
template <class T, size_t K>
struct is_array<std::array<T, K>> : std::true_type {};
}  // namespace detail

template <class Fn, class... Args>
auto in_double(Fn&& fn, float first, Args... rest) {
    const auto r = fn(double(first), double(rest)...);
    if constexpr (detail::is_array<std::decay_t<decltype(r)>>::value) {
        std::array<float, std::tuple_size_v<std::decay_t<decltype(r)>>> out;
        for (size_t k = 0; k < out.size(); ++k) out[k] = static_cast<float>(r[k]);
        return out;
    } else {
        return static_cast<float>(r);
    }
}

}  // namespace wb::simd
