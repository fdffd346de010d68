// A piecewise-constant density on the unit square: a width x height grid of
// non-negative weights, each cell's density proportional to its weight.
// Sampled as a marginal over rows (from the row sums) and a conditional
// within the chosen row, each by inverting its piecewise-linear CDF
// (pbrt-v3, sec. 13.6.7). What an environment map is importance-sampled by
// (renderer/emitters/envmap.h), and a warp of its own (the warp checks).
#pragma once

#include "renderer/core/math.h"

#include <cstddef>
#include <vector>

namespace wb::warp {

struct PiecewiseTables;

class PiecewiseConstant2D {
public:
    // `weights` row by row, row 0 first (v in [0, 1 / height)); each finite
    // and >= 0, width and height >= 1 (std::invalid_argument otherwise). An
    // all-zero grid is allowed: its density is 0 everywhere and sample()
    // reports pdf 0.
    PiecewiseConstant2D(std::vector<float> weights, int width, int height);
    PiecewiseConstant2D() : PiecewiseConstant2D({1.0f}, 1, 1) {}

    int width() const { return width_; }
    int height() const { return height_; }
    // Sum of the weights (double: a 10^4 sun over 10^5 sky texels keeps its digits).
    double total() const { return total_; }
    float weight(int x, int y) const { return weights_[size_t(y) * size_t(width_) + size_t(x)]; }

    // The point for the variate u in [0, 1)^2, inside the cell the variate
    // chose (never rounded onto a neighbour), and its density.
    Point2f sample(const Point2f& u, float* pdf = nullptr) const;
    // The same for n variates, in SIMD batches (piecewise_constant_formulas.h:
    // the same bits).
    void sample_n(size_t n, const Point2f* u, Point2f* out, float* pdf) const;
    // Density at p with respect to area on [0, 1]^2: weight * width * height / total.
    float pdf(const Point2f& p) const;
    // pdf() of n points in SIMD batches (the same bits).
    void pdf_n(size_t n, const Point2f* p, float* out) const;
    // The variate that sample() maps to p (the inverse of both CDFs).
    Point2f invert(const Point2f& p) const;

    // Cell of p (clamped to the grid).
    int column_of(float x) const;
    int row_of(float y) const;

private:
    int width_, height_;
    std::vector<float> weights_;
    double total_ = 0;
    float density_scale_ = 0;       // width * height / total (0 for an all-zero grid)
    std::vector<float> marginal_;    // height + 1 entries, 0 ... 1
    std::vector<float> conditional_; // per row, width + 1 entries, 0 ... 1
    std::vector<int> marginal_guide_;     // height entries (build_guide)
    std::vector<int> conditional_guide_;  // per row, width entries

    const float* row_cdf(int row) const { return conditional_.data() + size_t(row) * size_t(width_ + 1); }
    // What the formulas read (piecewise_constant_formulas.h).
    PiecewiseTables tables() const;
};

// The interval of a CDF (count + 1 entries from 0 to 1) that u falls in: the
// last entry <= u, so that empty intervals (zero weights) are never chosen
// (formula::find_interval at one lane).
int find_interval(const float* cdf, int count, float u);

// The guide table of a CDF (Chen and Asau 1974; Devroye 1986, sec. III.2.4):
// guide[j] = find_interval(cdf, count, j / count) for the count equal
// buckets of [0, 1). find_guided starts at u's bucket and walks to the last
// entry <= u, which is find_interval's answer for every u (a walk in both
// directions, so a bucket index rounded either way still ends there), in
// about one step where the weights are not too uneven, and in none inside a
// sun texel's jump: the binary search's dependent loads were a quarter of
// an environment map's chi2 test.
void build_guide(const float* cdf, int count, int* guide);
int find_guided(const float* cdf, int count, const int* guide, float u);

}  // namespace wb::warp
