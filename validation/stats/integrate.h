// Adaptive 2D cubature with error control.
//
// The basic rule is Genz and Malik's degree-7 rule with an embedded degree-5
// rule (A. C. Genz, A. A. Malik, "An adaptive algorithm for numerical
// integration over an n-dimensional rectangular region", J. Comput. Appl.
// Math. 6(4), 1980), 17 points in 2D. The difference of the two rules is the
// error estimate of a rectangle; the rectangle with the largest error is
// halved along the axis whose fourth divided difference is largest, until the
// summed error is below the tolerance or the evaluation budget is spent.
// A fixed rule (Mitsuba's 4x4 trapezoid, Nori's depth-6 Simpson) can miss a
// lobe narrower than its spacing; this one keeps refining where the error is.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace wb::stats {

struct IntegrationResult {
    double value = 0;
    double error = 0;  // estimated absolute error
    uint64_t evaluations = 0;
    bool converged = false;
};

// An integrand may return a plain double, or an Evaluation naming the smooth
// piece of the domain the point lies in. A rectangle whose rule points see
// more than one piece straddles a discontinuity (a horizon, the edge of a
// support), which no polynomial rule resolves and whose error the rule
// difference can miss: its error is then taken as its area times the largest
// integrand magnitude seen, so that it is refined until it is negligible.
struct Evaluation {
    double value;
    int piece;
};

struct IntegrationOptions {
    double absolute_tolerance = 1e-6;
    uint64_t max_evaluations = 1 << 20;
    // The cell is cut into initial_split^2 rectangles before adapting, so
    // that a feature between the 17 points of a single rule is less likely
    // to be missed entirely.
    int initial_split = 2;
};

namespace detail {

struct Rectangle {
    Eigen::Vector2d centre, half;
    double value, error;
    int split_axis;
};

// Genz-Malik weights for n = 2 (their eq. 3.3, normalised to a unit volume).
struct GenzMalik2D {
    static constexpr double lambda2 = 0.35856858280031809199;  // sqrt(9/70)
    static constexpr double lambda4 = 0.94868329805051379960;  // sqrt(9/10), also lambda3
    static constexpr double lambda5 = 0.68824720161168529772;  // sqrt(9/19)
    static constexpr double w1 = -3816.0 / 19683, w2 = 980.0 / 6561, w3 = 1020.0 / 19683, w4 = 200.0 / 19683,
                            w5 = 6859.0 / 19683 / 4;
    static constexpr double v1 = -971.0 / 729, v2 = 245.0 / 486, v3 = 65.0 / 1458, v4 = 25.0 / 729;
};

template <typename F>
Rectangle evaluate_rectangle(F& f, const Eigen::Vector2d& centre, const Eigen::Vector2d& half) {
    using R = GenzMalik2D;
    int min_piece = INT32_MAX, max_piece = INT32_MIN;
    // Pieces seen on each axis line through the centre (the centre and the
    // points at +-lambda2, +-lambda4 along that axis).
    int axis_min[2] = {INT32_MAX, INT32_MAX}, axis_max[2] = {INT32_MIN, INT32_MIN};
    double max_magnitude = 0;
    auto at = [&](double dx, double dy) {
        const auto e = f(Eigen::Vector2d(centre.x() + dx * half.x(), centre.y() + dy * half.y()));
        if constexpr (std::is_same_v<std::decay_t<decltype(e)>, Evaluation>) {
            min_piece = std::min(min_piece, e.piece);
            max_piece = std::max(max_piece, e.piece);
            for (int axis = 0; axis < 2; ++axis)
                if ((axis == 0 ? dy : dx) == 0) {
                    axis_min[axis] = std::min(axis_min[axis], e.piece);
                    axis_max[axis] = std::max(axis_max[axis], e.piece);
                }
            max_magnitude = std::max(max_magnitude, std::abs(e.value));
            return e.value;
        } else {
            return static_cast<double>(e);
        }
    };
    const double f0 = at(0, 0);
    double sum2 = 0, sum3 = 0, fourth_difference[2];
    for (int axis = 0; axis < 2; ++axis) {
        const double a = axis == 0 ? 1 : 0, b = 1 - a;
        const double s2 = at(a * R::lambda2, b * R::lambda2) + at(-a * R::lambda2, -b * R::lambda2);
        const double s3 = at(a * R::lambda4, b * R::lambda4) + at(-a * R::lambda4, -b * R::lambda4);
        sum2 += s2;
        sum3 += s3;
        // Fourth difference along the axis (Genz & Malik, section 3).
        constexpr double ratio = R::lambda2 * R::lambda2 / (R::lambda4 * R::lambda4);
        fourth_difference[axis] = std::abs(s2 - 2 * f0 - ratio * (s3 - 2 * f0));
    }
    const double sum4 = at(R::lambda4, R::lambda4) + at(-R::lambda4, R::lambda4) + at(R::lambda4, -R::lambda4) +
                        at(-R::lambda4, -R::lambda4);
    const double sum5 = at(R::lambda5, R::lambda5) + at(-R::lambda5, R::lambda5) + at(R::lambda5, -R::lambda5) +
                        at(-R::lambda5, -R::lambda5);
    const double volume = 4 * half.x() * half.y();
    const double degree7 = volume * (R::w1 * f0 + R::w2 * sum2 + R::w3 * sum3 + R::w4 * sum4 + R::w5 * sum5);
    const double degree5 = volume * (R::v1 * f0 + R::v2 * sum2 + R::v3 * sum3 + R::v4 * sum4);
    double error = std::abs(degree7 - degree5);
    int axis = fourth_difference[1] > fourth_difference[0] ? 1 : 0;
    if (min_piece < max_piece) {
        error = std::max(error, volume * max_magnitude);
        // Cut across the discontinuity: along the one axis line on which the
        // piece changes (a horizon or an edge parallel to the other axis,
        // where cutting along it would leave both halves straddling it);
        // the longer side when that is not known.
        const bool crosses_x = axis_min[0] < axis_max[0], crosses_y = axis_min[1] < axis_max[1];
        axis = crosses_x != crosses_y ? (crosses_y ? 1 : 0) : (half.y() > half.x() ? 1 : 0);
    }
    return {centre, half, degree7, error, axis};
}

inline constexpr uint64_t EvaluationsPerRule = 17;

}  // namespace detail

// Integral of f over [lo, hi]; `tolerance(value)` gives the admissible
// absolute error for the current estimate of the integral, so that the
// accuracy can follow the size of the answer (the chi-square test ties it to
// the expected count). Deterministic: no threads, no randomness.
template <typename F, typename Tolerance>
IntegrationResult integrate_adaptive(F&& f, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Tolerance&& tolerance,
                                     const IntegrationOptions& options = {}) {
    using detail::Rectangle;
    auto larger_error = [](const Rectangle& a, const Rectangle& b) { return a.error < b.error; };
    std::vector<Rectangle> heap;
    IntegrationResult result;
    const int n = std::max(options.initial_split, 1);
    const Eigen::Vector2d half = (hi - lo) / (2.0 * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d centre = lo + Eigen::Vector2d((2 * i + 1) * half.x(), (2 * j + 1) * half.y());
            heap.push_back(detail::evaluate_rectangle(f, centre, half));
            result.evaluations += detail::EvaluationsPerRule;
        }
    std::make_heap(heap.begin(), heap.end(), larger_error);
    auto totals = [&] {
        result.value = result.error = 0;
        for (const Rectangle& r : heap) {
            result.value += r.value;
            result.error += r.error;
        }
    };
    totals();
    while (result.error > tolerance(result.value)) {
        if (result.evaluations + 2 * detail::EvaluationsPerRule > options.max_evaluations) {
            result.converged = false;
            return result;
        }
        std::pop_heap(heap.begin(), heap.end(), larger_error);
        const Rectangle worst = heap.back();
        heap.pop_back();
        Eigen::Vector2d child_half = worst.half;
        child_half[worst.split_axis] /= 2;
        Eigen::Vector2d offset = Eigen::Vector2d::Zero();
        offset[worst.split_axis] = child_half[worst.split_axis];
        const Rectangle first = detail::evaluate_rectangle(f, worst.centre - offset, child_half);
        const Rectangle second = detail::evaluate_rectangle(f, worst.centre + offset, child_half);
        for (const Rectangle& child : {first, second}) {
            heap.push_back(child);
            std::push_heap(heap.begin(), heap.end(), larger_error);
        }
        result.evaluations += 2 * detail::EvaluationsPerRule;
        result.value += first.value + second.value - worst.value;
        result.error += first.error + second.error - worst.error;
        // Incremental sums drift; recompute exactly now and then.
        if (heap.size() % 256 == 0) totals();
    }
    totals();
    result.converged = result.error <= tolerance(result.value);
    return result;
}

}  // namespace wb::stats
