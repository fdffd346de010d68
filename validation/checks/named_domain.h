// The chi2 domains by name, for callers that name one (the Python module's
// chi2()): square, symmetric_square, disk, sphere, and with a centre the
// sharp-lobe domains: "sphere" warped around it (make_cone_domain) or
// "hemisphere", the hemisphere chart centred on it; their width comes from
// a pilot run of the sampler (lobe_domain.h), so a lobe of any width
// spreads over many cells.
#pragma once

#include "validation/stats/chi2.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wb::checks {

std::vector<std::string> domain_names();

struct NamedDomain {
    std::shared_ptr<const stats::Domain> domain;
    // Rows of the grid: those asked for, else 20, or 40 for the centred
    // domains (as the warps' and BSDFs' own cases).
    int rows = 20;
};

// InputError for an unknown name, a centre given with a planar domain, or a
// centre that is not a finite non-zero vector. `sample` is only run (its
// pilot) for centred domains.
NamedDomain make_named_domain(const std::string& name, const std::optional<stats::Vec3>& centre,
                              const stats::SampleBatchFunction& sample, uint64_t seed,
                              std::optional<int> rows = std::nullopt);

}  // namespace wb::checks
