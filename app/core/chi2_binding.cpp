#include "app/core/chi2_binding.h"

#include "app/core/subject.h"
#include "validation/checks/bsdf_checks.h"
#include "validation/checks/warp_checks.h"

#include <fmt/format.h>

namespace wb::gui {

namespace {

// The parameters a warp reads, from the selection (make_warp_case rejects
// any other).
std::map<std::string, std::string> warp_params(const Selection& s) {
    std::map<std::string, std::string> out;
    const auto all = s.parameters();
    for (const auto& name : warp_parameters(s.name))
        if (auto it = all.find(name); it != all.end()) out.insert(*it);
    if (auto it = s.extra.find("cos_theta_max"); it != s.extra.end()) out.insert(*it);
    return out;
}

}  // namespace

checks::Chi2Case make_chi2_case(const Selection& s) {
    // As `warpbench chi2` does (validation/cli/chi2.cpp): sharp BSDF lobes
    // keep the engine's split lobe domain unless a resolution is given.
    checks::Chi2Case c;
    if (!s.is_bsdf) {
        c = checks::make_warp_case(s.name, checks::ParamList(warp_params(s)), s.theta, s.phi, s.seed);
    } else {
        c = checks::make_bsdf_case(checks::make_bsdf_setup(s.name, bsdf_overrides(s)),
                                   checks::incident_direction(s.theta, s.phi), s.seed);
        if (c.domain->name().rfind("split", 0) != 0 && s.resolution == 0) checks::set_resolution(c, 20);
    }
    if (s.resolution > 0) checks::set_resolution(c, s.resolution);
    return c;
}

Chi2Run run_chi2(const Selection& s, JobControl&) {
    const checks::Chi2Case c = make_chi2_case(s);
    stats::Chi2Config config;
    config.samples = s.samples;
    config.res_x = c.res_x;
    config.res_y = c.res_y;
    config.seed = s.seed;
    Chi2Run run;
    run.result = stats::chi2_test(c.sample, c.pdf, *c.domain, config);
    run.subject = c.name;
    run.significance = config.significance;
    return run;
}

}  // namespace wb::gui
