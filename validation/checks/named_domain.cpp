#include "validation/checks/named_domain.h"

#include "renderer/core/log.h"
#include "validation/checks/lobe_domain.h"

#include <fmt/format.h>

namespace wb::checks {

std::vector<std::string> domain_names() { return {"square", "symmetric_square", "disk", "sphere", "hemisphere"}; }

NamedDomain make_named_domain(const std::string& name, const std::optional<stats::Vec3>& centre,
                              const stats::SampleFunction& sample, uint64_t seed) {
    const bool planar = name == "square" || name == "symmetric_square" || name == "disk";
    if (planar && centre) throw InputError(fmt::format("domain '{}' is planar: it takes no center", name));
    if (name == "square") return {stats::make_square_domain()};
    if (name == "symmetric_square") return {stats::make_symmetric_square_domain()};
    if (name == "disk") return {stats::make_disk_domain()};
    if (name != "sphere" && name != "hemisphere") {
        std::string known;
        for (const auto& n : domain_names()) known += (known.empty() ? "" : ", ") + n;
        throw InputError(fmt::format("unknown domain '{}': expected one of {}", name, known));
    }
    if (name == "sphere" && !centre) return {stats::make_sphere_domain()};
    const stats::Vec3 c = centre.value_or(stats::Vec3(0, 0, 1));
    if (!c.allFinite() || c.norm() == 0) throw InputError("center: expected a finite non-zero direction");
    const stats::Vec3 d = c.normalized();
    if (name == "sphere") {
        const double k = pilot_cone_spread(sample, d, seed).value_or(ConeSpread{}).median;
        return {stats::make_warped_sphere_domain(d, k), 40};
    }
    const bool upper = d.z() >= 0;
    const double k = pilot_lobe_width(sample, d, upper, seed).value_or(1.0);
    return {stats::make_hemisphere_domain(d, k, upper), 40};
}

stats::SampleFunction buffered(stats::SampleBatchFunction batch, size_t chunk) {
    struct Buffer {
        std::vector<stats::Sample> samples;
        size_t next = 0;
    };
    auto buffer = std::make_shared<Buffer>();
    return [batch = std::move(batch), chunk, buffer](IndependentSampler& sampler) {
        if (buffer->next == buffer->samples.size()) {
            buffer->samples.resize(chunk);
            batch(sampler, chunk, buffer->samples.data());
            buffer->next = 0;
        }
        return buffer->samples[buffer->next++];
    };
}

}  // namespace wb::checks
