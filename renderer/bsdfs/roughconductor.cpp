#include "renderer/bsdfs/roughconductor.h"

#include "renderer/bsdfs/bsdf_kernels.h"
#include "renderer/bsdfs/bsdf_params.h"
#include "renderer/bsdfs/half_vector.h"
#include "renderer/bsdfs/shading.h"

#include <algorithm>
#include <typeinfo>
#include <vector>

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
    return formula::conductor_pdf(normal_pdf(rec.wi, hv.h), hv.wo_h);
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
    const float weight = formula::conductor_weight(dist_.D(h), dist_.G(wi, rec.wo, h), wo_h, wi.z(), pdf_h);
    return {reflectance_ * weight, formula::conductor_pdf(pdf_h, wo_h)};
}

void RoughConductor::eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const {
    if (!batches(typeid(RoughConductor))) return BSDF::eval_n(n, recs, out);
    std::vector<float> value(n);
    WB_SIMD_CALL(rough_conductor_eval_pdf_n, n, recs, microfacet_params(), value.data(), nullptr);
    for (size_t i = 0; i < n; ++i) out[i] = reflectance_ * value[i];
}

void RoughConductor::pdf_n(size_t n, const BSDFQuery* recs, float* out) const {
    if (!batches(typeid(RoughConductor))) return BSDF::pdf_n(n, recs, out);
    WB_SIMD_CALL(rough_conductor_eval_pdf_n, n, recs, microfacet_params(), nullptr, out);
}

void RoughConductor::sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const {
    // The SIMD kernel composes sample()'s formulas.
    if (!batches(typeid(RoughConductor))) return BSDF::sample_n(n, recs, u_lobe, u, out);
    SampleBuffers& s = SampleBuffers::of_size(n);
    SampleInputs in;
    in.recs = recs;
    in.u = u;
    WB_SIMD_CALL(rough_conductor_sample_n, n, in, microfacet_params(), s.arrays());
    for (size_t i = 0; i < n; ++i) {
        BSDFQuery& rec = recs[i];
        if (s.status[i] != SampleStatus::NoDirection) rec.wo = s.wo[i];
        if (s.status[i] != SampleStatus::Sampled) {
            out[i] = no_sample(rec);
            continue;
        }
        rec.measure = Measure::SolidAngle;
        rec.lobe = Lobe::GlossyReflection;
        rec.eta = 1.0f;
        out[i] = {reflectance_ * s.weight[i], s.pdf[i]};
    }
}

void RoughConductor::sample_directions_n(const Vector3f& wi, size_t n, const VariateColumns& u, const SampledDirections& out) const {
    if (!batches(typeid(RoughConductor))) return BSDF::sample_directions_n(wi, n, u, out);
    WB_SIMD_CALL(rough_conductor_sample_n, n, direction_inputs(wi, u), microfacet_params(), direction_outputs(out));
    std::fill(out.lobe, out.lobe + n, Lobe::GlossyReflection);
}

std::string RoughConductor::to_string() const { return fmt::format("roughconductor({})", parameters()); }

}  // namespace wb
