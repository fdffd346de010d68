#include "renderer/warps/piecewise_constant_2d.h"

#include "renderer/core/one_lane.h"
#include "renderer/warps/piecewise_constant_formulas.h"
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

// One lane of the formulas' table reads: base[row * row_length + i].
float read_entry(const float* base, float row, int row_length, float i) {
    return base[size_t(row) * size_t(row_length) + size_t(i)];
}
float read_entry(const int* base, float row, int row_length, float i) {
    return float(base[size_t(row) * size_t(row_length) + size_t(i)]);
}

}  // namespace

int find_interval(const float* cdf, int count, float u) {
    return int(formula::find_interval(u, count, [&](float i) { return read_entry(cdf, 0, 0, i); }));
}

void build_guide(const float* cdf, int count, int* guide) {
    for (int j = 0; j < count; ++j) guide[j] = find_interval(cdf, count, float(j) / float(count));
}

int find_guided(const float* cdf, int count, const int* guide, float u) {
    return int(formula::find_guided(u, count, [&](float i) { return read_entry(cdf, 0, 0, i); },
                                    [&](float b) { return read_entry(guide, 0, 0, b); })
                   .index);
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

PiecewiseTables PiecewiseConstant2D::tables() const {
    return {marginal_.data(), marginal_guide_.data(), conditional_.data(), conditional_guide_.data(), weights_.data(),
            width_, height_, density_scale_};
}

void PiecewiseConstant2D::sample_n(size_t n, const Point2f* u, Point2f* out, float* pdf) const {
    if (n == 1) {  // the renderer's one sample: no batch to fill
        out[0] = sample(u[0], pdf);
        return;
    }
    thread_local std::vector<float> density;
    density.resize(pdf ? 0 : n);
    WB_SIMD_CALL(piecewise_constant_2d_n, n, tables(), u, out, pdf ? pdf : density.data());
}

// The renderer's one sample: the formulas at one lane.
Point2f PiecewiseConstant2D::sample(const Point2f& u, float* pdf) const {
    const auto read = [](const auto* base, float row, int row_length, float i) { return read_entry(base, row, row_length, i); };
    const auto s = formula::piecewise_constant_sample(simd::one_lane(u), tables(), read);
    if (pdf) *pdf = s.pdf;
    return {s.p.x, s.p.y};
}

float PiecewiseConstant2D::pdf(const Point2f& p) const {
    const auto weight_at = [&](float column, float row) { return read_entry(weights_.data(), row, width_, column); };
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
