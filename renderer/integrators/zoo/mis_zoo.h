// The MIS bug zoo: integrator weight rules with one classic mistake, so
// that `warpbench check` can show its partition-of-unity check catches them
// (validation/checks/mis_checks.h). Never used for rendering.
#pragma once

#include "renderer/integrators/mis.h"

#include <string>
#include <vector>

namespace wb::mis_zoo {

struct Entry {
    std::string name;
    std::string bug;        // one line
    std::string caught_by;  // "mis_partition"
    MisRule rule;           // the correct rule with the one step changed
};

Entry balance_light_power_bsdf();

// All of the above, in this order.
std::vector<Entry> catalog();

}  // namespace wb::mis_zoo
