#include "renderer/bsdfs/rough_bsdf.h"

#include "renderer/bsdfs/bsdf_params.h"

#include <typeinfo>

namespace wb {
namespace {

MicrofacetDistribution make_distribution(const Properties& props) {
    const Roughness alpha = read_roughness(props, 0.1f);
    return {read_distribution(props, MicrofacetType::Beckmann), alpha.u, alpha.v, SmithG1::WalterRational};
}

}  // namespace

RoughBSDF::RoughBSDF(const SceneNode& node)
    // Mitsuba's defaults: Beckmann, alpha 0.1, visible normals. The Beckmann
    // G1 of eval (and of the sample weight) is Walter et al. 2007's rational
    // approximation (eq. 27), as in Mitsuba 3 (MicrofacetDistribution::smith_g1;
    // tests/data/mitsuba-values.json: with the exact erf form eval was up to
    // 8e-4 below Mitsuba's at alpha 0.1 and theta 80 deg). The visible-normal
    // pdf keeps the exact G1 (MicrofacetDistribution::pdf_visible): it is the
    // density of the exact visible normals that are sampled.
    // alpha_u/alpha_v: Mitsuba's anisotropic roughness (x and y of the local frame).
    : dist_(make_distribution(node.props)),
      sample_visible_(node.props.get_bool("sample_visible", true)) {}

Vector3f RoughBSDF::sample_normal(const Vector3f& wi, const Point2f& u) const {
    return sample_visible_ ? dist_.sample_visible(wi, u) : dist_.sample(u);
}

float RoughBSDF::normal_pdf(const Vector3f& wi, const Vector3f& m) const {
    return sample_visible_ ? dist_.pdf_visible(wi, m) : dist_.pdf(m);
}

MicrofacetParams RoughBSDF::microfacet_params() const {
    return {dist_.alpha_u(), dist_.alpha_v(), dist_.type() == MicrofacetType::Beckmann, dist_.smith_g1() == SmithG1::WalterRational,
            sample_visible_};
}

bool RoughBSDF::batches(const std::type_info& own_class) const { return typeid(*this) == own_class; }

SampleInputs RoughBSDF::direction_inputs(const Vector3f& wi, const VariateColumns& u) {
    SampleInputs in;
    in.wi = wi;
    in.u_lobe = u.u_lobe;
    in.u_x = u.x;
    in.u_y = u.y;
    return in;
}

SampleArrays RoughBSDF::direction_outputs(const SampledDirections& out) {
    SampleArrays columns{};
    columns.wo_x = out.x, columns.wo_y = out.y, columns.wo_z = out.z, columns.sampled = out.sampled;
    return columns;
}

std::string RoughBSDF::parameters() const {
    const std::string alpha = dist_.isotropic() ? fmt::format("alpha={}", dist_.alpha_u())
                                                : fmt::format("alpha_u={}, alpha_v={}", dist_.alpha_u(), dist_.alpha_v());
    return fmt::format("distribution={}, {}, sample_visible={}", wb::to_string(dist_.type()), alpha, sample_visible_);
}

}  // namespace wb
