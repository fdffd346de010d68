// Included first by a kernel file compiled once per instruction set
// (wb_simd_kernels in CMake defines WB_SIMD_ISA as sse2, sse42, avx2 or
// avx512): the batch types of that instruction set, in its namespace.
//
//   namespace wb::simd::WB_SIMD_ISA { void my_kernel(...) { ... Floats ... } }
#pragma once

// The one non-template inline function of xsimd that the kernels call
// (sin/cos range reduction of huge arguments), renamed per instruction set
// before xsimd is read: otherwise every kernel object emits it with its own
// flags and the linker keeps one copy for all, an AVX-512 one on the SSE2
// path (found by scripts/check-simd-isolation; docs/performance.md). A
// kernel file includes this header first, before anything that reads xsimd.
#ifdef XSIMD_HPP
#error "renderer/core/simd_target.h must be the first include of a kernel file"
#endif
#define WB_SIMD_PASTE_(a, b) a##b
#define WB_SIMD_PASTE(a, b) WB_SIMD_PASTE_(a, b)
#define __kernel_rem_pio2 WB_SIMD_PASTE(wb_kernel_rem_pio2_, WB_SIMD_ISA)

#include "renderer/core/simd.h"
#include "renderer/core/simd_isa.h"

#ifndef WB_SIMD_ISA
#error "a kernel file is compiled through wb_simd_kernels (CMake), which defines WB_SIMD_ISA"
#endif

#include <immintrin.h>

// simd::in_double for a batch of floats (the one-lane form is in simd.h):
// declared here, before the formula headers that call it, because its
// conversions are instructions of the kernel's instruction set.
namespace wb::simd {
namespace detail {
// Lanes [half * N/2, (half + 1) * N/2) of N floats as N/2 doubles, and two
// such halves back as floats: one conversion instruction each (the same
// roundings as static_cast). Through memory, lane by lane, the conversions
// were most of the cost of a formula evaluated in double.
template <class A>
xsimd::batch<double, A> widen(const xsimd::batch<float, A>& f, int half) {
    if constexpr (std::is_same_v<A, xsimd::avx512f>) {
        const __m512 v = f;
        return _mm512_cvtps_pd(half == 0 ? _mm512_castps512_ps256(v)
                                         : _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(v), 1)));
    } else if constexpr (std::is_same_v<A, xsimd::avx2>) {
        const __m256 v = f;
        return _mm256_cvtps_pd(half == 0 ? _mm256_castps256_ps128(v) : _mm256_extractf128_ps(v, 1));
    } else {
        static_assert(std::is_same_v<A, xsimd::sse2> || std::is_same_v<A, xsimd::sse4_2>, "an instruction set without widen()");
        const __m128 v = f;
        return _mm_cvtps_pd(half == 0 ? v : _mm_movehl_ps(v, v));
    }
}

template <class A>
xsimd::batch<float, A> narrow(const xsimd::batch<double, A>& low, const xsimd::batch<double, A>& high) {
    if constexpr (std::is_same_v<A, xsimd::avx512f>) {
        const __m256 l = _mm512_cvtpd_ps(low), h = _mm512_cvtpd_ps(high);
        return _mm512_castpd_ps(_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_castps_pd(l)), _mm256_castps_pd(h), 1));
    } else if constexpr (std::is_same_v<A, xsimd::avx2>) {
        return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(low)), _mm256_cvtpd_ps(high), 1);
    } else {
        return _mm_movelh_ps(_mm_cvtpd_ps(low), _mm_cvtpd_ps(high));
    }
}
}  // namespace detail

template <class A, class Fn, class... Args>
auto in_double(Fn&& fn, const xsimd::batch<float, A>& first, const Args&... rest) {
    using Floats = xsimd::batch<float, A>;
    static_assert(Floats::size == 2 * xsimd::batch<double, A>::size);
    const auto low = fn(detail::widen(first, 0), detail::widen(rest, 0)...);
    const auto high = fn(detail::widen(first, 1), detail::widen(rest, 1)...);
    using R = std::decay_t<decltype(low)>;
    if constexpr (detail::is_array<R>::value) {
        std::array<Floats, std::tuple_size_v<R>> out;
        for (size_t m = 0; m < out.size(); ++m) out[m] = detail::narrow(low[m], high[m]);
        return out;
    } else {
        return detail::narrow(low, high);
    }
}

}  // namespace wb::simd

namespace wb::simd::WB_SIMD_ISA {

#define WB_SIMD_ARCH_sse2 xsimd::sse2
#define WB_SIMD_ARCH_sse42 xsimd::sse4_2
#define WB_SIMD_ARCH_avx2 xsimd::avx2
#define WB_SIMD_ARCH_avx512 xsimd::avx512f
#define WB_SIMD_ARCH_OF(isa) WB_SIMD_ARCH_##isa
#define WB_SIMD_ARCH_EXPAND(isa) WB_SIMD_ARCH_OF(isa)
using Arch = WB_SIMD_ARCH_EXPAND(WB_SIMD_ISA);
using Floats = xsimd::batch<float, Arch>;
using Doubles = xsimd::batch<double, Arch>;

// Lanes are filled from, and written back to, arrays of structures one
// group at a time: lane k of group `first` is item first + k, and a short
// last group repeats its first item in the unused lanes (computed, never
// written back). No formula is instantiated for one lane here: a kernel file
// is compiled with its instruction set's flags, and a scalar instantiation
// emitted in it could be the copy the linker keeps for the renderer.
template <class T, class Get>
xsimd::batch<T, Arch> gather(size_t first, size_t count, Get&& get) {
    constexpr size_t N = xsimd::batch<T, Arch>::size;
    alignas(64) T values[N];
    for (size_t k = 0; k < N; ++k) values[k] = get(first + (k < count ? k : 0));
    return xsimd::batch<T, Arch>::load_aligned(values);
}

// Lane k is base[index[k]], by the hardware's gather instruction where
// there is one: xsimd 8.1's batch::gather passes its AVX2 and AVX-512
// gathers one template argument too many and so always takes its generic
// lane-by-lane copy (9 % of an environment map's test).
template <class T>
xsimd::batch<T, Arch> gather_at(const T* base, const xsimd::batch<xsimd::as_integer_t<T>, Arch>& index) {
    constexpr bool avx512 = std::is_same_v<Arch, xsimd::avx512f>, avx2 = std::is_same_v<Arch, xsimd::avx2>;
    if constexpr (avx512 && std::is_same_v<T, float>)
        return _mm512_i32gather_ps(index, base, sizeof(float));
    else if constexpr (avx512 && std::is_same_v<T, double>)
        return _mm512_i64gather_pd(index, base, sizeof(double));
    else if constexpr (avx2 && std::is_same_v<T, float>)
        return _mm256_i32gather_ps(base, index, sizeof(float));
    else if constexpr (avx2 && std::is_same_v<T, double>)
        return _mm256_i64gather_pd(base, index, sizeof(double));
    else if constexpr (avx512 && std::is_same_v<T, int32_t>)
        return _mm512_i32gather_epi32(index, base, sizeof(int32_t));
    else if constexpr (avx2 && std::is_same_v<T, int32_t>)
        return _mm256_i32gather_epi32(base, index, sizeof(int32_t));
    else
        return xsimd::batch<T, Arch>::gather(base, index);
}

// gather() from memory: lane k is the T at byte (first + k) * stride of
// `base` (a field of an array of structures, or a plain array). A full group
// is one load (stride sizeof(T)) or one hardware gather; the scalar loads
// of gather() filled a buffer that the vector load then read back, a stall
// for every group (a sixth of a cheap chi2 test's time).
template <class T>
class StridedLanes {
    using Index = xsimd::batch<xsimd::as_integer_t<T>, Arch>;
    static constexpr size_t N = xsimd::batch<T, Arch>::size;

public:
    // The index is computed in registers: built in memory lane by lane, it
    // would stall like gather() does.
    StridedLanes(const T* base, size_t stride_bytes)
        : base_(reinterpret_cast<const char*>(base)),
          stride_(stride_bytes),
          index_(Index::load_aligned(lane_numbers) * Index(static_cast<xsimd::as_integer_t<T>>(stride_bytes / sizeof(T)))) {}

    xsimd::batch<T, Arch> operator()(size_t first, size_t count) const {
        if (count == N && stride_ == sizeof(T)) return xsimd::batch<T, Arch>::load_unaligned(at(first));
        if (count == N && stride_ % sizeof(T) == 0) return gather_at(at(first), index_);
        return gather<T>(first, count, [&](size_t i) { return *at(i); });
    }

private:
    alignas(64) static constexpr xsimd::as_integer_t<T> lane_numbers[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    const T* at(size_t i) const { return reinterpret_cast<const T*>(base_ + i * stride_); }
    const char* base_;
    size_t stride_;
    Index index_;
};

// The lanes of a field of an array of structures: strided(&items[0].field, sizeof(Item)).
template <class T>
StridedLanes<T> strided(const T* field_of_first, size_t stride_bytes = sizeof(T)) {
    return StridedLanes<T>(field_of_first, stride_bytes);
}

template <class T, class Put>
void scatter(const xsimd::batch<T, Arch>& lanes, size_t first, size_t count, Put&& put) {
    constexpr size_t N = xsimd::batch<T, Arch>::size;
    alignas(64) T values[N];
    lanes.store_aligned(values);
    for (size_t k = 0; k < count && k < N; ++k) put(first + k, values[k]);
}

// Lanes [0, count) to out[first ..], one store for a full group; nothing for a null array.
inline void store_lanes(float* out, const xsimd::batch<float, Arch>& lanes, size_t first, size_t count) {
    if (!out) return;
    if (count == xsimd::batch<float, Arch>::size) return lanes.store_unaligned(out + first);
    scatter(lanes, first, count, [&](size_t i, float v) { out[i] = v; });
}

// body(first, count) for groups of `lanes` items covering [0, n).
template <class Body>
void for_each_group(size_t n, size_t lanes, Body&& body) {
    for (size_t first = 0; first < n; first += lanes) body(first, n - first < lanes ? n - first : lanes);
}

}  // namespace wb::simd::WB_SIMD_ISA
