// The formulas of the piecewise-constant 2D distribution
// (piecewise_constant_2d.h), written once over the lane type F (float, or a
// batch of floats: renderer/core/simd.h): the table searches, the point in
// the cell they chose, its density. piecewise_constant_2d.cpp calls them
// with F = float (the renderer's one sample), warp_kernels.cpp with the
// batch of each instruction set (an environment map's million samples).
//
// Table indices travel as F, exact integers (a grid far below 2^24 cells a
// side), so that an index and its variate share one mask type; the tables
// are read through the caller's accessors: an array read for one lane,
// hardware gathers in the kernels.
#pragma once

#include "renderer/core/simd.h"

namespace wb::warp::formula {

using simd::Vec2;

// Within interval `index` (of `count`, each 1 / count wide) of a piecewise-
// constant density whose CDF rises from cdf_lo to cdf_hi across it, the
// point where the CDF reaches u: the CDF is linear there, so
// x = (index + (u - cdf_lo) / (cdf_hi - cdf_lo)) / count (pbrt-v3, eq. 13.5).
template <class F>
F piecewise_constant_point(const F& u, const F& cdf_lo, const F& cdf_hi, const F& index, float inv_count) {
    const F t = (u - cdf_lo) / (cdf_hi - cdf_lo);
    return (index + t) * F(inv_count);
}

// Its density on the unit square: the cell's weight over the mean weight,
// weight * (width * height / total).
template <class F>
F piecewise_constant_density(const F& weight, float density_scale) {
    return weight * F(density_scale);
}

// The cell of x in [0, 1] among `count` cells of width 1 / count, as an
// integral lane value: floor(x count), the last cell's right edge (x = 1)
// kept in it.
template <class F>
F piecewise_constant_cell(const F& x, int count) {
    return simd::clamp(simd::floor(x * F(float(count))), F(0.0f), F(float(count - 1)));
}

// The density at p: its cell's (weight(column, row)) inside [0, 1]^2, 0
// outside (and for NaN, whose cell is looked up at 0).
template <class F, class Weight>
F piecewise_constant_pdf(const Vec2<F>& p, int width, int height, float density_scale, Weight&& weight) {
    const auto inside = p.x >= F(0.0f) && p.x <= F(1.0f) && p.y >= F(0.0f) && p.y <= F(1.0f);
    const F x = simd::select(inside, p.x, F(0.0f)), y = simd::select(inside, p.y, F(0.0f));
    const F w = weight(piecewise_constant_cell(x, width), piecewise_constant_cell(y, height));
    return simd::select(inside, piecewise_constant_density(w, density_scale), F(0.0f));
}

// The interval of a CDF (count + 1 entries from 0 to 1, entry(i) the i-th)
// that u falls in: the last entry <= u, so that empty intervals (zero
// weights) are never chosen. std::upper_bound's position minus one, halving
// without branches (upper_bound's unpredictable jumps were a fifth of an
// environment map's chi2 test); the entries before `first` all satisfy it
// (entry 0 = 0 <= u, else the interval is clamped to 0 anyway).
template <class F, class Entry>
F find_interval(const F& u, int count, Entry&& entry) {
    F first(0.0f);
    for (int length = count + 1; length > 1;) {
        const int half = length / 2;
        const F middle = first + F(float(half));
        first = simd::select(!(u < entry(middle)), middle, first);
        length -= half;
    }
    const F i = simd::select(u < entry(F(0.0f)), first - F(1.0f), first);
    return simd::clamp(i, F(0.0f), F(float(count - 1)));
}

// A CDF interval: its index i and its ends entry(i), entry(i + 1).
template <class F>
struct Interval {
    F index, lo, hi;
};

// find_interval's interval from the guide table (build_guide, guide(b) its
// b-th entry): start at u's bucket's entry, then walk down while u is below
// the interval's start and up while it is at or past its end. The ends the
// walk last compared are the interval's (for a batch, gathers not made
// twice). For u outside [0, 1) (no bucket), the binary search.
template <class F, class Entry, class Guide>
Interval<F> find_guided(const F& u, int count, Entry&& entry, Guide&& guide) {
    const auto inside = u >= F(0.0f) && u < F(1.0f);
    const F bucket = simd::min(simd::floor(simd::select(inside, u, F(0.0f)) * F(float(count))), F(float(count - 1)));
    const F zero(0.0f), one(1.0f), last(float(count - 1));
    Interval<F> at{guide(bucket), zero, zero};
    for (;;) {
        at.lo = entry(at.index);
        const auto down = at.index > zero && u < at.lo;
        if (!simd::any(down)) break;
        at.index = simd::select(down, at.index - one, at.index);
    }
    for (;;) {
        at.hi = entry(at.index + one);
        const auto up = at.index < last && !(u < at.hi);
        if (!simd::any(up)) break;
        at.index = simd::select(up, at.index + one, at.index);
        at.lo = simd::select(up, at.hi, at.lo);
    }
    if (simd::all(inside)) return at;
    const F index = simd::select(inside, at.index, find_interval(u, count, entry));
    return {index, entry(index), entry(index + one)};
}

// x inside cell `index` of `count`: the point the CDF gives, nudged one
// float at a time back into the cell where rounding put it on a neighbour.
template <class F>
F keep_in_cell(F x, const F& index, int count) {
    for (auto above = piecewise_constant_cell(x, count) > index; simd::any(above);
         above = piecewise_constant_cell(x, count) > index)
        x = simd::select(above, simd::nextafter(x, F(0.0f)), x);
    for (auto below = piecewise_constant_cell(x, count) < index; simd::any(below);
         below = piecewise_constant_cell(x, count) < index)
        x = simd::select(below, simd::nextafter(x, F(1.0f)), x);
    return x;
}

template <class F>
struct PiecewiseSample {
    Vec2<F> p;
    F pdf;
};

// The sample for the variate u of a grid's tables `t` (PiecewiseTables,
// warp_kernels.h): its row from the marginal CDF over rows, its column from
// that row's conditional CDF (pbrt-v3, sec. 13.6.7), the point inside that
// cell, and the cell's density (0 for an all-zero grid, whose density
// scale is 0). read(base, row, row_length, i) is base[row * row_length + i]
// as F, the index computed in integers (an 8k x 4k map's conditional CDFs
// have more entries than a float counts exactly).
template <class F, class Tables, class Read>
PiecewiseSample<F> piecewise_constant_sample(const Vec2<F>& u, const Tables& t, Read&& read) {
    const F zero(0.0f);
    const auto row = find_guided(u.y, t.height, [&](const F& i) { return read(t.marginal, zero, 0, i); },
                                 [&](const F& b) { return read(t.marginal_guide, zero, 0, b); });
    const auto column = find_guided(u.x, t.width, [&](const F& i) { return read(t.conditional, row.index, t.width + 1, i); },
                                    [&](const F& b) { return read(t.conditional_guide, row.index, t.width, b); });
    const F x = piecewise_constant_point(u.x, column.lo, column.hi, column.index, 1.0f / float(t.width));
    const F y = piecewise_constant_point(u.y, row.lo, row.hi, row.index, 1.0f / float(t.height));
    return {{keep_in_cell(x, column.index, t.width), keep_in_cell(y, row.index, t.height)},
            piecewise_constant_density(read(t.weights, row.index, t.width, column.index), t.density_scale)};
}

}  // namespace wb::warp::formula
