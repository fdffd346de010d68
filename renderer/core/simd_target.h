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
        if (count == N && stride_ % sizeof(T) == 0) return xsimd::batch<T, Arch>::gather(at(first), index_);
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

// body(first, count) for groups of `lanes` items covering [0, n).
template <class Body>
void for_each_group(size_t n, size_t lanes, Body&& body) {
    for (size_t first = 0; first < n; first += lanes) body(first, n - first < lanes ? n - first : lanes);
}

}  // namespace wb::simd::WB_SIMD_ISA
