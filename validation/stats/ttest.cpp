#include "validation/stats/ttest.h"

#include "validation/stats/special_functions.h"

#include <fmt/format.h>

#include <cmath>

namespace wb::stats {

void OnlineMoments::merge(const OnlineMoments& other) {
    if (other.n_ == 0) return;
    const double n = static_cast<double>(n_), m = static_cast<double>(other.n_);
    const double delta = other.mean_ - mean_;
    mean_ += delta * m / (n + m);
    m2_ += other.m2_ + delta * delta * n * m / (n + m);
    n_ += other.n_;
}

TTestResult t_test(const OnlineMoments& moments, double reference, double significance) {
    TTestResult r;
    r.mean = moments.mean();
    r.reference = reference;
    r.variance = moments.variance();
    r.samples = moments.count();
    r.dof = r.samples > 1 ? static_cast<double>(r.samples - 1) : 0.0;
    if (!std::isfinite(r.mean)) {
        r.reason = fmt::format("the mean is {}", r.mean);
        return r;
    }
    if (r.samples < 2) {
        r.reason = "the t-test needs at least two samples";
        return r;
    }
    if (r.variance == 0) {
        const bool equal = std::abs(r.mean - reference) <= 1e-5 * std::max(1.0, std::abs(reference));
        r.statistic = equal ? 0 : std::copysign(INFINITY, r.mean - reference);
        r.p_value = equal ? 1 : 0;
    } else {
        r.statistic = (r.mean - reference) / std::sqrt(r.variance / static_cast<double>(r.samples));
        r.p_value = student_t_two_sided(r.statistic, r.dof);
    }
    r.accepted = r.p_value >= significance;
    if (!r.accepted)
        r.reason = fmt::format("mean {:.6g} vs reference {:.6g}: t = {:.3g}, p = {:.3g} < {:.3g}", r.mean, reference,
                               r.statistic, r.p_value, significance);
    return r;
}

}  // namespace wb::stats
