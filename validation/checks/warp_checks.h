// Chi-square cases for the warps of renderer/warps (and their zoo variants).
#pragma once

#include "validation/checks/chi2_case.h"

#include <string>
#include <vector>

namespace wb::checks {

// Every warp name `make_warp_case` knows.
std::vector<std::string> warp_names();

// The chi2 case for warp `name`. Parameters: alpha (microfacet warps),
// cos_theta_max (spherical cap); theta/phi in degrees give wi for the
// visible-normal warps. Sharp microfacet warps (alpha < SharpLobeAlpha) are
// binned in the lobe domain centred on +z. Unknown names or parameters are
// input errors.
Chi2Case make_warp_case(const std::string& name, ParamList params, float theta_deg, float phi_deg, uint64_t seed);

// The configurations `check` runs: (name, parameters, theta).
struct WarpConfiguration {
    std::string name;
    std::map<std::string, std::string> params;
    float theta_deg = 0;
    bool zoo = false;  // a deliberately wrong warp: expected to fail
};
std::vector<WarpConfiguration> warp_suite();

}  // namespace wb::checks
