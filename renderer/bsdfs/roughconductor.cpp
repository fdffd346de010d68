#include "renderer/bsdfs/roughconductor.h"

#include "renderer/bsdfs/bsdf_params.h"
#include "renderer/bsdfs/half_vector.h"
#include "renderer/bsdfs/shading.h"

namespace wb {
RoughConductor::RoughConductor(const SceneNode& node)
    : RoughBSDF(node), reflectance_(read_albedo(node.props, "specular_reflectance", Color3f::Ones())) {
    require_material_none(node.props);
}

Color3f RoughConductor::eval(const BSDFQuery& rec) const {
    if (!rec.solid_angle_above()) return Color3f::Zero();
    const Vector3f h = half_vector(rec.wi, rec.wo).h;
    // Walter et al. 2007, eq. 20 with F = 1
    const float value = dist_.D(h) * dist_.G(rec.wi, rec.wo, h) / (4.0f * rec.wi.z() * rec.wo.z());
    return reflectance_ * value;
}

float RoughConductor::pdf(const BSDFQuery& rec) const {
    if (!rec.solid_angle_above()) return 0.0f;
    const HalfVector hv = half_vector(rec.wi, rec.wo);
    if (!(hv.wo_h > 0.0f)) return 0.0f;
    // Reflection Jacobian dω_h / dω_o = 1 / (4 |wo.h|) (Walter et al. 2007, eq. 14)
    return normal_pdf(rec.wi, hv.h) / (4.0f * hv.wo_h);
}

BSDFSample RoughConductor::sample(BSDFQuery& rec, float, const Point2f& u) const {
    const Vector3f wi = rec.wi;
    if (wi.z() <= 0.0f) return no_sample(rec);
    const Vector3f m = sample_normal(wi, u);
    if (wi.dot(m) <= 0.0f) return no_sample(rec);
    rec.wo = reflect(wi, m);
    if (rec.wo.z() <= 0.0f) return no_sample(rec);
    // Evaluated at the half-vector of the float wo and with wo.h, exactly as
    // pdf() does, so that sample and pdf agree even for grazing facets.
    const HalfVector hv = half_vector(wi, rec.wo);
    const Vector3f& h = hv.h;
    const float wo_h = hv.wo_h;
    const float pdf_h = normal_pdf(wi, h);
    if (!(wo_h > 0.0f) || !(pdf_h > 0.0f)) return no_sample(rec);
    rec.measure = Measure::SolidAngle;
    rec.lobe = Lobe::GlossyReflection;
    rec.eta = 1.0f;
    // f cos_o / pdf with pdf = pdf_h / (4 wo.h):
    //   R D G wo.h / (cos_i pdf_h)  (= R G1(wo) for visible normals, as wo.h = wi.h)
    const float weight = dist_.D(h) * dist_.G(wi, rec.wo, h) * wo_h / (wi.z() * pdf_h);
    return {reflectance_ * weight, pdf_h / (4.0f * wo_h)};
}

std::string RoughConductor::to_string() const { return fmt::format("roughconductor({})", parameters()); }

}  // namespace wb
