// Student's t-test of an estimator's mean against a reference value (Nori's
// ttest): samples are accumulated online (Welford 1962), the statistic is
// t = (mean - reference) / sqrt(variance / n) with n - 1 degrees of freedom,
// and the p-value is two-sided.
#pragma once

#include <cstdint>
#include <string>

namespace wb::stats {

// Running mean and variance, numerically stable (Welford's update:
// m_n = m_{n-1} + (x - m_{n-1}) / n, M2_n = M2_{n-1} + (x - m_{n-1})(x - m_n)).
class OnlineMoments {
public:
    void add(double x) {
        ++n_;
        const double delta = x - mean_;
        mean_ += delta / static_cast<double>(n_);
        m2_ += delta * (x - mean_);
    }
    // Combines two accumulators (Chan et al. 1979), so that chunks can be
    // accumulated in parallel and merged in a fixed order.
    void merge(const OnlineMoments& other);

    uint64_t count() const { return n_; }
    double mean() const { return mean_; }
    // Unbiased sample variance.
    double variance() const { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0.0; }

private:
    uint64_t n_ = 0;
    double mean_ = 0, m2_ = 0;
};

struct TTestResult {
    double mean = 0, reference = 0, variance = 0;
    uint64_t samples = 0;
    double statistic = 0;
    double dof = 0;
    double p_value = 0;
    bool accepted = false;
    std::string reason;  // empty when accepted
};

// Rejects when p < significance. A NaN/Inf mean fails outright. With zero
// variance (a deterministic estimator) the verdict is whether the mean equals
// the reference to float precision (relative 1e-5).
TTestResult t_test(const OnlineMoments& moments, double reference, double significance);

}  // namespace wb::stats
