#include "validation/checks/named_domain.h"

#include "renderer/core/log.h"
#include "validation/checks/lobe_domain.h"

#include <fmt/format.h>

namespace wb::checks {

std::vector<std::string> domain_names() { return {"square", "symmetric_square", "disk", "sphere", "hemisphere"}; }

NamedDomain make_named_domain(const std::string& name, const std::optional<stats::Vec3>& centre,
                              const stats::SampleBatchFunction& sample, uint64_t seed, std::optional<int> rows) {
    const bool planar = name == "square" || name == "symmetric_square" || name == "disk";
    if (planar && centre) throw InputError(fmt::format("domain '{}' is planar: it takes no center", name));
    if (rows && *rows <= 0) throw InputError(fmt::format("res: expected a positive number of rows, got {}", *rows));
    const int plain_rows = rows.value_or(20), centred_rows = rows.value_or(40);
    if (name == "square") return {stats::make_square_domain(), plain_rows};
    if (name == "symmetric_square") return {stats::make_symmetric_square_domain(), plain_rows};
    if (name == "disk") return {stats::make_disk_domain(), plain_rows};
    if (name != "sphere" && name != "hemisphere") {
        std::string known;
        for (const auto& n : domain_names()) known += (known.empty() ? "" : ", ") + n;
        throw InputError(fmt::format("unknown domain '{}': expected one of {}", name, known));
    }
    if (name == "sphere" && !centre) return {stats::make_sphere_domain(), plain_rows};
    const stats::Vec3 c = centre.value_or(stats::Vec3(0, 0, 1));
    if (!c.allFinite() || c.norm() == 0) throw InputError("center: expected a finite non-zero direction");
    const stats::Vec3 d = c.normalized();
    if (name == "sphere") return {make_cone_domain(sample, d, centred_rows, seed), centred_rows};
    const bool upper = d.z() >= 0;
    const double k = pilot_lobe_width(sample, d, upper, seed).value_or(1.0);
    return {stats::make_hemisphere_domain(d, k, upper), centred_rows};
}

}  // namespace wb::checks
