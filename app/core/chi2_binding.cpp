#include "app/core/chi2_binding.h"

#include "app/core/subject.h"

namespace wb::gui {

namespace {

// The parameters a warp reads, from the selection.
std::vector<std::pair<std::string, std::string>> warp_params(const Selection& s) {
    std::vector<std::pair<std::string, std::string>> out;
    if (const auto declared = declared_parameters(s)) {
        for (const DeclaredParam& d : *declared)
            if (auto it = s.extra.find(d.name); it != s.extra.end()) out.emplace_back(*it);
        return out;
    }
    const auto all = s.parameters();
    for (const auto& name : warp_parameters(s.name))
        if (auto it = all.find(name); it != all.end()) out.emplace_back(*it);
    if (auto it = s.extra.find("cos_theta_max"); it != s.extra.end()) out.emplace_back(*it);
    return out;
}

}  // namespace

checks::Chi2Request chi2_request(const Selection& s, double significance) {
    checks::Chi2Request r;
    (s.is_bsdf ? r.bsdf : r.warp) = s.name;
    r.params = s.is_bsdf ? bsdf_overrides(s) : warp_params(s);
    r.theta_deg = s.theta;
    r.phi_deg = s.phi;
    r.samples = s.samples;
    r.seed = s.seed;
    r.resolution = s.resolution;
    r.significance = significance;
    return r;
}

Chi2Run run_chi2(const Selection& s, double significance) {
    const checks::Chi2Request request = chi2_request(s, significance);
    const checks::Chi2Case c = checks::make_chi2_case(request);
    return {checks::run_chi2(c, request), c.name, significance};
}

}  // namespace wb::gui
