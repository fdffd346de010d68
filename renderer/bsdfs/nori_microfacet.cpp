#include "renderer/bsdfs/nori_microfacet.h"

#include "renderer/bsdfs/bsdf_kernels.h"
#include "renderer/bsdfs/bsdf_params.h"
#include "renderer/bsdfs/fresnel.h"
#include "renderer/bsdfs/half_vector.h"
#include "renderer/bsdfs/ior.h"
#include "renderer/bsdfs/shading.h"
#include "renderer/warps/warps.h"

#include <typeinfo>
#include <vector>

namespace wb {
NoriMicrofacet::NoriMicrofacet(const SceneNode& node)
    : dist_(MicrofacetType::Beckmann, read_alpha(node.props, 0.1f), SmithG1::WalterRational),
      eta_(read_ior(node.props, "int_ior", 1.5046f) / read_ior(node.props, "ext_ior", 1.000277f)),
      kd_(read_albedo(node.props, "kd", Color3f::Constant(0.5f))),
      ks_(1.0f - kd_.maxCoeff()) {}

float NoriMicrofacet::coating_fresnel(const Vector3f& wi, const Vector3f&, const Vector3f& h) const {
    return fresnel_dielectric(wi.dot(h), eta_).reflectance;
}

Color3f NoriMicrofacet::eval(const BSDFQuery& rec) const {
    if (!rec.solid_angle_above()) return Color3f::Zero();
    const Vector3f h = half_vector(rec.wi, rec.wo).h;
    const float specular = ks_ * dist_.D(h) * coating_fresnel(rec.wi, rec.wo, h) * dist_.G(rec.wi, rec.wo, h) /
                           (4.0f * rec.wi.z() * rec.wo.z());
    return value(specular);
}

float NoriMicrofacet::pdf(const BSDFQuery& rec) const {
    if (!rec.solid_angle_above()) return 0.0f;
    const HalfVector hv = half_vector(rec.wi, rec.wo);
    // Reflection Jacobian J_h = 1 / (4 h.wo) (Walter et al. 2007, eq. 14)
    const float specular = hv.wo_h > 0.0f ? ks_ * dist_.pdf(hv.h) / (4.0f * hv.wo_h) : 0.0f;
    return specular + (1.0f - ks_) * warp::square_to_cosine_hemisphere_pdf(rec.wo);
}

BSDFSample NoriMicrofacet::sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const {
    if (rec.wi.z() <= 0.0f) return no_sample(rec);
    const bool specular = u_lobe < ks_;
    rec.wo = specular ? reflect(rec.wi, dist_.sample(u)) : warp::square_to_cosine_hemisphere(u);
    if (rec.wo.z() <= 0.0f) return no_sample(rec);
    rec.measure = Measure::SolidAngle;
    rec.lobe = specular ? Lobe::GlossyReflection : Lobe::DiffuseReflection;
    rec.eta = 1.0f;
    // A mixture of two lobes: the weight is the full f cos / pdf.
    const float pdf = this->pdf(rec);
    if (!(pdf > 0.0f)) return no_sample(rec);
    return {eval(rec) * rec.wo.z() / pdf, pdf};
}

bool NoriMicrofacet::batches() const { return typeid(*this) == typeid(NoriMicrofacet) && eta_ != 1.0f; }

void NoriMicrofacet::eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const {
    if (!batches()) return BSDF::eval_n(n, recs, out);
    std::vector<float> specular(n);
    WB_SIMD_CALL(nori_microfacet_eval_pdf_n, n, recs, dist_.alpha_u(), eta_, ks_, specular.data(), nullptr);
    for (size_t i = 0; i < n; ++i) out[i] = recs[i].solid_angle_above() ? value(specular[i]) : Color3f::Zero();
}

void NoriMicrofacet::pdf_n(size_t n, const BSDFQuery* recs, float* out) const {
    if (!batches()) return BSDF::pdf_n(n, recs, out);
    WB_SIMD_CALL(nori_microfacet_eval_pdf_n, n, recs, dist_.alpha_u(), eta_, ks_, nullptr, out);
}

void NoriMicrofacet::sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const {
    if (!batches()) return BSDF::sample_n(n, recs, u_lobe, u, out);
    std::vector<Vector3f> wo(n);
    std::vector<float> pdf(n), specular(n);
    std::vector<uint8_t> lobe(n);
    std::vector<SampleStatus> status(n);
    SampleInputs in;
    in.recs = recs;
    in.u_lobe = u_lobe;
    in.u = u;
    WB_SIMD_CALL(nori_microfacet_sample_n, n, in, dist_.alpha_u(), eta_, ks_,
                 SampleArrays{wo.data(), nullptr, pdf.data(), status.data(), nullptr, lobe.data(), specular.data()});
    for (size_t i = 0; i < n; ++i) {
        BSDFQuery& rec = recs[i];
        if (status[i] != SampleStatus::NoDirection) rec.wo = wo[i];
        // sample() sets the measure once wo is above the surface, before the pdf test.
        if (status[i] != SampleStatus::NoDirection && !(rec.wo.z() <= 0.0f)) rec.measure = Measure::SolidAngle;
        if (status[i] != SampleStatus::Sampled) {
            out[i] = no_sample(rec);
            continue;
        }
        rec.lobe = lobe[i] ? Lobe::GlossyReflection : Lobe::DiffuseReflection;
        rec.eta = 1.0f;
        out[i] = {value(specular[i]) * rec.wo.z() / pdf[i], pdf[i]};
    }
}

std::string NoriMicrofacet::to_string() const {
    return fmt::format("microfacet(alpha={}, eta={}, kd=[{}, {}, {}])", dist_.alpha_u(), eta_, kd_.x(), kd_.y(),
                       kd_.z());
}

}  // namespace wb
