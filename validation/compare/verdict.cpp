#include "validation/compare/verdict.h"

#include <fmt/format.h>

namespace wb::compare {

const char* to_string(Verdict v) {
    switch (v) {
        case Verdict::Pass: return "PASS";
        case Verdict::Warning: return "WARNING";
        default: return "FAILURE";
    }
}

std::string deciding_metric(const ImagePair& images, const VerdictOptions& options) {
    if (options.metric.empty()) return images.has_test_variance || images.has_reference_variance ? "z" : "relmse";
    if (options.metric != "z" && options.metric != "relmse" && options.metric != "mse" && options.metric != "mae")
        throw InputError(fmt::format("unknown metric '{}': expected z, relmse, mse or mae", options.metric));
    return options.metric;
}

double metric_value(const std::string& metric, const ImageMetrics& m) {
    if (metric == "mse") return m.mse;
    if (metric == "mae") return m.mae;
    return m.relmse;
}

Verdict judge(const Comparison& c, const std::string& metric, const VerdictOptions& options) {
    if (metric == "z") {
        if (!c.z_test.passed) return Verdict::Failure;
        return c.z_test.rejected > 0 ? Verdict::Warning : Verdict::Pass;
    }
    const double value = metric_value(metric, c.metrics);
    if (c.metrics.nonfinite > 0 || value > options.fail.value_or(1e-3)) return Verdict::Failure;
    return options.warn && value > *options.warn ? Verdict::Warning : Verdict::Pass;
}

}  // namespace wb::compare
