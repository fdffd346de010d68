// Domains for sharp lobes: the sphere split into two hemisphere charts
// (stats/domain.h), each centred on the lobe of its hemisphere, with the
// width parameter k of each chart estimated from a pilot run of the sampler.
//
// The pilot uses its own sampler streams, disjoint from those of the test,
// so the domain does not depend on the samples it bins: the test stays exact
// whatever k is (k only decides how well the lobe is spread over the cells).
#pragma once

#include "validation/stats/chi2.h"

#include <memory>
#include <optional>

namespace wb::checks {

// Lobes with roughness below this are tested in the lobe domain; rougher
// ones in the plain (phi, cos theta) sphere.
inline constexpr double SharpLobeAlpha = 0.05;

// Width k of the chart centred on `centre`: the median over pilot samples of
// |w|^2 (the chart's natural width), taken per mixture component (Sample::
// component) and the narrowest of the components that drew enough pilot
// samples to have a stable median. A single median over a mixture lands on
// the wide lobe whenever it drew more than half the samples (Nori's
// microfacet: diffuse plus a lobe of alpha 0.001), and the sharp lobe then
// falls between the integration points of the first row. Nothing when no
// pilot sample fell in that hemisphere.
std::optional<double> pilot_lobe_width(const stats::SampleBatchFunction& sample, const stats::Vec3& centre, bool upper,
                                       uint64_t seed);

// The spread of a sampler's directions around `centre`, from a pilot run:
// the median and the largest 1 - cos of their angle to the centre. The
// median is the width k of a warped sphere domain centred there
// (stats::make_warped_sphere_domain): half of the rows then cover the inner
// half of the samples (a light seen from afar is a lobe of width ~ its
// solid angle / 2 pi). Nothing when every pilot sample was absorbed.
struct ConeSpread {
    double median = 1, max = 2;
};
std::optional<ConeSpread> pilot_cone_spread(const stats::SampleBatchFunction& sample, const stats::Vec3& centre,
                                            uint64_t seed);

// The warped sphere centred on `centre` (stats::make_warped_sphere_domain)
// for a sampler whose directions fill a cone around it (a light seen from a
// point), binned with `rows` rows; the sphere itself when the pilot draws
// nothing.
std::unique_ptr<stats::Domain> make_cone_domain(const stats::SampleBatchFunction& sample, const stats::Vec3& centre,
                                                int rows, uint64_t seed);

// Split sphere with the upper chart centred on `upper_centre` and the lower
// one on `lower_centre`.
std::unique_ptr<stats::Domain> make_lobe_domain(const stats::SampleBatchFunction& sample, const stats::Vec3& upper_centre,
                                                const stats::Vec3& lower_centre, uint64_t seed);

}  // namespace wb::checks
