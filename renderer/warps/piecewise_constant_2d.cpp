#include "renderer/warps/piecewise_constant_2d.h"

#include "renderer/core/one_lane.h"
#include "renderer/warps/warp_formulas.h"
#include "renderer/warps/warp_kernels.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wb::warp {
namespace {

// The CDF of `count` weights starting at `w` (stride apart), normalised to
// end at exactly 1; a zero sum gives the uniform CDF (never sampled: its
// row has no mass, but its entries stay finite). Summed in double.
void build_cdf(const float* w, size_t stride, int count, float* cdf) {
    double sum = 0;
    for (int i = 0; i < count; ++i) sum += double(w[size_t(i) * stride]);
    double running = 0;
    cdf[0] = 0;
    for (int i = 0; i < count; ++i) {
        running += sum > 0 ? double(w[size_t(i) * stride]) : 1.0;
        cdf[i + 1] = float(running / (sum > 0 ? sum : double(count)));
    }
    cdf[count] = 1.0f;
}

}  // namespace

int find_interval(const float* cdf, int count, float u) {
    // The last entry e with !(u < e), as std::upper_bound's position minus
    // one, halving without branches: upper_bound's unpredictable jumps were
    // a fifth of an environment map's chi2 test. The entries before `first`
    // all satisfy it (cdf[0] = 0 <= u, else i = 0 is clamped anyway).
    const float* first = cdf;
    for (size_t length = size_t(count) + 1; length > 1;) {
        const size_t half = length / 2;
        first = !(u < first[half]) ? first + half : first;
        length -= half;
    }
    const int i = int(first - cdf) - (u < cdf[0] ? 1 : 0);
    return std::clamp(i, 0, count - 1);
}

void build_guide(const float* cdf, int count, int* guide) {
    for (int j = 0; j < count; ++j) guide[j] = find_interval(cdf, count, float(j) / float(count));
}

int find_guided(const float* cdf, int count, const int* guide, float u) {
    if (!(u >= 0.0f && u < 1.0f)) return find_interval(cdf, count, u);
    int i = guide[std::min(int(u * float(count)), count - 1)];
    while (i > 0 && u < cdf[i]) --i;
    while (i + 1 < count && !(u < cdf[i + 1])) ++i;
    return i;
}

PiecewiseConstant2D::PiecewiseConstant2D(std::vector<float> weights, int width, int height)
    : width_(width), height_(height), weights_(std::move(weights)) {
    if (width < 1 || height < 1 || weights_.size() != size_t(width) * size_t(height))
        throw std::invalid_argument(fmt::format("PiecewiseConstant2D: {} weights for a {} x {} grid", weights_.size(), width, height));
    for (float w : weights_)
        if (!(w >= 0) || !std::isfinite(w)) throw std::invalid_argument(fmt::format("PiecewiseConstant2D: weight {} is not finite and >= 0", w));
    std::vector<float> row_sums(size_t(height), 0.0f);
    conditional_.resize(size_t(height) * size_t(width + 1));
    for (int y = 0; y < height; ++y) {
        double sum = 0;
        for (int x = 0; x < width; ++x) sum += double(weight(x, y));
        row_sums[size_t(y)] = float(sum);
        total_ += sum;
        build_cdf(&weights_[size_t(y) * size_t(width)], 1, width, conditional_.data() + size_t(y) * size_t(width + 1));
    }
    marginal_.resize(size_t(height) + 1);
    build_cdf(row_sums.data(), 1, height, marginal_.data());
    marginal_guide_.resize(size_t(height));
    build_guide(marginal_.data(), height, marginal_guide_.data());
    conditional_guide_.resize(size_t(height) * size_t(width));
    for (int y = 0; y < height; ++y) build_guide(row_cdf(y), width, conditional_guide_.data() + size_t(y) * size_t(width));
    density_scale_ = total_ > 0 ? float(double(width) * double(height) / total_) : 0.0f;
}

int PiecewiseConstant2D::column_of(float x) const { return int(formula::piecewise_constant_cell(x, width_)); }
int PiecewiseConstant2D::row_of(float y) const { return int(formula::piecewise_constant_cell(y, height_)); }

float PiecewiseConstant2D::keep_in_cell(float x, int index, int count) const {
    const auto cell = [&](float v) { return int(formula::piecewise_constant_cell(v, count)); };
    while (cell(x) > index) x = std::nextafter(x, 0.0f);
    while (cell(x) < index) x = std::nextafter(x, 1.0f);
    return x;
}

PiecewiseLookup PiecewiseConstant2D::lookup(const Point2f& u) const {
    PiecewiseLookup l;
    l.u = u;
    l.row = find_guided(marginal_.data(), height_, marginal_guide_.data(), u.y());
    l.row_lo = marginal_[size_t(l.row)];
    l.row_hi = marginal_[size_t(l.row) + 1];
    const float* cdf = row_cdf(l.row);
    l.column = find_guided(cdf, width_, conditional_guide_.data() + size_t(l.row) * size_t(width_), u.x());
    l.column_lo = cdf[l.column];
    l.column_hi = cdf[l.column + 1];
    l.weight = weight(l.column, l.row);
    return l;
}

Point2f PiecewiseConstant2D::kept_in_cell(const Point2f& p, const PiecewiseLookup& l) const {
    return {keep_in_cell(p.x(), l.column, width_), keep_in_cell(p.y(), l.row, height_)};
}

void PiecewiseConstant2D::sample_n(size_t n, const Point2f* u, Point2f* out, float* pdf) const {
    // The table searches, one sample at a time (a binary search per lane
    // has no SIMD form worth its shuffles); then the arithmetic in batches.
    if (n == 1) {
        float density_of_one;
        out[0] = sample(u[0], pdf ? pdf : &density_of_one);
        return;
    }
    thread_local std::vector<PiecewiseLookup> lookups;
    thread_local std::vector<float> density;
    lookups.resize(n);
    density.resize(n);
    for (size_t i = 0; i < n; ++i) lookups[i] = lookup(u[i]);
    float* pdf_out = pdf ? pdf : density.data();
    WB_SIMD_CALL(piecewise_constant_2d_n, n, lookups.data(), 1.0f / float(width_), 1.0f / float(height_), density_scale_,
                 out, pdf_out);
    for (size_t i = 0; i < n; ++i) {
        out[i] = kept_in_cell(out[i], lookups[i]);
        if (!(total_ > 0)) pdf_out[i] = 0;
    }
}

// The renderer's one sample: the one-lane formulas.
Point2f PiecewiseConstant2D::sample(const Point2f& u, float* pdf) const {
    const PiecewiseLookup l = lookup(u);
    const Point2f p{formula::piecewise_constant_point(l.u.x(), l.column_lo, l.column_hi, float(l.column), 1.0f / float(width_)),
                    formula::piecewise_constant_point(l.u.y(), l.row_lo, l.row_hi, float(l.row), 1.0f / float(height_))};
    if (pdf) *pdf = total_ > 0 ? formula::piecewise_constant_density(l.weight, density_scale_) : 0.0f;
    return kept_in_cell(p, l);
}

float PiecewiseConstant2D::pdf(const Point2f& p) const {
    const auto weight_at = [&](float column, float row) { return weight(int(column), int(row)); };
    return formula::piecewise_constant_pdf(simd::one_lane(p), width_, height_, density_scale_, weight_at);
}

void PiecewiseConstant2D::pdf_n(size_t n, const Point2f* p, float* out) const {
    if (n == 1) {  // the renderer's one query: no batch to fill
        out[0] = pdf(p[0]);
        return;
    }
    WB_SIMD_CALL(piecewise_constant_pdf_n, n, p, weights_.data(), width_, height_, density_scale_, out);
}

Point2f PiecewiseConstant2D::invert(const Point2f& p) const {
    // Each CDF is linear across a cell: u = C_j + (x count - j) (C_{j+1} - C_j).
    const int row = row_of(p.y()), column = column_of(p.x());
    const float* cdf = row_cdf(row);
    const float t_row = std::clamp(p.y() * float(height_) - float(row), 0.0f, 1.0f);
    const float t_column = std::clamp(p.x() * float(width_) - float(column), 0.0f, 1.0f);
    const float uy = marginal_[size_t(row)] + t_row * (marginal_[size_t(row) + 1] - marginal_[size_t(row)]);
    const float ux = cdf[column] + t_column * (cdf[column + 1] - cdf[column]);
    return {std::min(ux, OneMinusEpsilon), std::min(uy, OneMinusEpsilon)};
}

}  // namespace wb::warp
