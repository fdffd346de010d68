#include "renderer/bsdfs/roughdielectric.h"

#include "renderer/bsdfs/bsdf_params.h"
#include "renderer/bsdfs/fresnel.h"
#include "renderer/bsdfs/half_vector.h"
#include "renderer/bsdfs/ior.h"
#include "renderer/bsdfs/roughdielectric_formulas.h"
#include "renderer/bsdfs/shading.h"

#include <typeinfo>
#include <vector>

namespace wb {
namespace {

Vector3f upper(const Vector3f& w) { return w.z() < 0.0f ? Vector3f(-w) : w; }

}  // namespace

// What eval(), pdf() and sample() share for one (wi, wo) pair.
struct RoughDielectric::Geometry {
    bool reflection;
    double eta;     // relative eta along the path (1 for reflection)
    HalfVector hv;  // generalised half-vector (+z side) and its cosines
    // The lobe's Fresnel factor: F for reflection, 1 - F for refraction.
    float fresnel;
};

RoughDielectric::RoughDielectric(const SceneNode& node)
    : RoughBSDF(node),
      eta_(read_ior(node.props, "int_ior", 1.5046f) / read_ior(node.props, "ext_ior", 1.000277f)),
      index_matched_(eta_ == 1.0f),
      reflectance_(read_albedo(node.props, "specular_reflectance", Color3f::Ones())),
      transmittance_(read_albedo(node.props, "specular_transmittance", Color3f::Ones())) {}

HalfVector RoughDielectric::half_vector(const Vector3f& wi, const Vector3f& wo, double eta) const {
    return wb::half_vector(wi, wo, eta);
}

float RoughDielectric::refraction_jacobian(const HalfVector& hv, double eta) const {
    return formula::refraction_jacobian(static_cast<float>(eta * eta), hv.wo_h, hv.projected_sum);
}

MicrofacetDistribution RoughDielectric::sampling_distribution(const Vector3f& wi) const {
    if (sample_visible_) return dist_;
    // Walter et al. 2007, sec. 5.3: a slightly wider lobe keeps weights bounded.
    return dist_.scaled(1.2f - 0.2f * std::sqrt(std::abs(wi.z())));
}

Vector3f RoughDielectric::sample_normal(const Vector3f& wi, const Point2f& u) const {
    const MicrofacetDistribution d = sampling_distribution(wi);
    return sample_visible_ ? d.sample_visible(wi, u) : d.sample(u);
}

float RoughDielectric::normal_pdf(const Vector3f& wi, const Vector3f& m) const {
    const MicrofacetDistribution d = sampling_distribution(wi);
    return sample_visible_ ? d.pdf_visible(wi, m) : d.pdf(m);
}

// Valid configurations only: wi and wo off the horizon, a proper half-vector
// and both directions on the sides of h that Walter's chi+ terms require
// (wi.h has the sign of cos_i, wo.h that of cos_o).
bool RoughDielectric::geometry(const BSDFQuery& rec, double eta, const HalfVector& hv, Geometry& g) const {
    const float cos_i = rec.wi.z(), cos_o = rec.wo.z();
    if (rec.measure != Measure::SolidAngle || cos_i == 0.0f || cos_o == 0.0f || hv.h.z() <= 0.0f) return false;
    g.reflection = cos_i * cos_o > 0.0f;
    g.eta = eta;
    g.hv = hv;
    if (hv.wi_h * cos_i <= 0.0f || hv.wo_h * cos_o <= 0.0f) return false;
    // Refraction: 1 - F from both cosines, reciprocal and free of cancellation
    // (fresnel.h); reflection: wo.h = wi.h, Snell is fine.
    g.fresnel = g.reflection ? fresnel_dielectric(hv.wi_h, eta_).reflectance
                             : fresnel_transmittance_pair(hv.wi_h, hv.wo_h, static_cast<float>(eta));
    return true;
}

bool RoughDielectric::geometry(const BSDFQuery& rec, Geometry& g) const {
    const bool reflection = rec.wi.z() * rec.wo.z() > 0.0f;
    const double eta = reflection ? 1.0 : relative_eta(rec.wi.z());
    return geometry(rec, eta, half_vector(rec.wi, rec.wo, eta), g);
}

Color3f RoughDielectric::value(const BSDFQuery& rec, const Geometry& g) const {
    const float dg = dist_.D(g.hv.h) * dist_.G(rec.wi, rec.wo, g.hv.h);
    const float cos_io = std::abs(rec.wi.z() * rec.wo.z());
    if (g.reflection) return reflectance_ * formula::reflection_value(g.fresnel, dg, cos_io);
    return transmittance_ * formula::refraction_value(g.fresnel, dg, g.hv.wi_h, g.hv.wo_h, cos_io, g.hv.projected_sum);
}

float RoughDielectric::density(const Geometry& g, float pdf_m) const {
    if (g.reflection) return formula::reflection_density(g.fresnel, pdf_m, g.hv.wo_h);
    return g.fresnel * pdf_m * refraction_jacobian(g.hv, g.eta);
}

Color3f RoughDielectric::pass_through_eval(const BSDFQuery& rec) const {
    const bool straight = rec.measure == Measure::Discrete && rec.wi.z() != 0.0f && matches_delta(rec.wo, -rec.wi);
    return straight ? Color3f(transmittance_ / std::abs(rec.wo.z())) : Color3f::Zero();
}

Color3f RoughDielectric::eval(const BSDFQuery& rec) const {
    if (index_matched_) return pass_through_eval(rec);
    Geometry g;
    return geometry(rec, g) ? value(rec, g) : Color3f::Zero();
}

float RoughDielectric::pdf(const BSDFQuery& rec) const {
    if (index_matched_) return pass_through_eval(rec).isZero() ? 0.0f : 1.0f;
    Geometry g;
    return geometry(rec, g) ? density(g, normal_pdf(upper(rec.wi), g.hv.h)) : 0.0f;
}

BSDFSample RoughDielectric::sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const {
    const Vector3f wi = rec.wi;
    const float cos_i = wi.z();
    if (cos_i == 0.0f) return no_sample(rec);
    if (index_matched_) {
        rec.wo = -wi;
        rec.measure = Measure::Discrete;
        rec.lobe = Lobe::SpecularTransmission;
        rec.eta = 1.0f;
        return {transmittance_, 1.0f};
    }
    // Sample m as seen from the side wi is on; m is always on the +z side.
    const Vector3f m = sample_normal(upper(wi), u);
    const float wi_m = wi.dot(m);
    if (wi_m * cos_i <= 0.0f) return no_sample(rec);

    // The lobe is chosen only now that F(wi.m) is known.
    const FresnelResult fr = fresnel_dielectric(wi_m, eta_);
    const bool reflection = u_lobe < fr.reflectance;
    rec.wo = reflection ? reflect(wi, m) : refract(wi, m, fr.cos_theta_t, fr.eta_ti).normalized();
    rec.measure = Measure::SolidAngle;
    const bool right_side = reflection ? cos_i * rec.wo.z() > 0.0f : cos_i * rec.wo.z() < 0.0f;
    // Everything below is evaluated at the half-vector of the float wo, the
    // one pdf() will see, so that sample and pdf agree to round-off.
    const double eta = reflection ? 1.0 : refraction_eta(cos_i);
    Geometry g;
    if (!right_side || !geometry(rec, eta, wb::half_vector(wi, rec.wo, eta), g)) return no_sample(rec);
    const float pdf_m = normal_pdf(upper(wi), g.hv.h);
    const float pdf = density(g, pdf_m);
    if (!(pdf > 0.0f) || !(pdf_m > 0.0f)) return no_sample(rec);

    rec.lobe = reflection ? Lobe::GlossyReflection : Lobe::GlossyTransmission;
    rec.eta = static_cast<float>(eta);
    const float weight = formula::dielectric_weight(dist_.D(g.hv.h), dist_.G(wi, rec.wo, g.hv.h), cos_i, pdf_m,
                                                    reflection ? g.hv.wo_h : g.hv.wi_h,
                                                    reflection ? 1.0f : static_cast<float>(eta * eta));
    return {(reflection ? reflectance_ : transmittance_) * weight, pdf};
}

// The kernels' distribution of normals for these queries, when it is one:
// the BSDF's own with visible normals; without them Walter's widened lobe,
// whose factor depends on |wi.z| alone, so the queries must share it (a
// chi2 test's and the consistency checks' batches do; others take the
// one-query loop).
std::optional<MicrofacetParams> RoughDielectric::batched_normals(size_t n, const BSDFQuery* recs) const {
    if (n == 0) return batched_normals(Vector3f::UnitZ());
    const float cos_i = std::abs(recs[0].wi.z());
    for (size_t i = 1; i < n && !sample_visible_; ++i)
        if (!(std::abs(recs[i].wi.z()) == cos_i)) return std::nullopt;
    return batched_normals(recs[0].wi);
}

std::optional<MicrofacetParams> RoughDielectric::batched_normals(const Vector3f& wi) const {
    if (index_matched_ || !batches(typeid(RoughDielectric))) return std::nullopt;
    MicrofacetParams normals = microfacet_params();
    if (sample_visible_) return normals;
    const MicrofacetDistribution widened = sampling_distribution(wi);
    normals.alpha_u = widened.alpha_u();
    normals.alpha_v = widened.alpha_v();
    return normals;
}

void RoughDielectric::eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const {
    if (index_matched_ || !batches(typeid(RoughDielectric))) return BSDF::eval_n(n, recs, out);
    std::vector<float> value(n);
    const MicrofacetParams dist = microfacet_params();  // eval's D and G: the normals' distribution is not read
    WB_SIMD_CALL(rough_dielectric_eval_pdf_n, n, recs, dist, dist, eta_, value.data(), nullptr);
    for (size_t i = 0; i < n; ++i)
        out[i] = (recs[i].wi.z() * recs[i].wo.z() > 0.0f ? reflectance_ : transmittance_) * value[i];
}

void RoughDielectric::pdf_n(size_t n, const BSDFQuery* recs, float* out) const {
    const auto normals = batched_normals(n, recs);
    if (!normals) return BSDF::pdf_n(n, recs, out);
    WB_SIMD_CALL(rough_dielectric_eval_pdf_n, n, recs, microfacet_params(), *normals, eta_, nullptr, out);
}

void RoughDielectric::sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const {
    // The SIMD kernel composes sample()'s formulas.
    const auto normals = batched_normals(n, recs);
    if (!normals) return BSDF::sample_n(n, recs, u_lobe, u, out);
    SampleBuffers& s = SampleBuffers::of_size(n);
    SampleInputs in;
    in.recs = recs;
    in.u_lobe = u_lobe;
    in.u = u;
    WB_SIMD_CALL(rough_dielectric_sample_n, n, in, microfacet_params(), *normals, eta_, s.arrays());
    for (size_t i = 0; i < n; ++i) {
        BSDFQuery& rec = recs[i];
        if (s.status[i] == SampleStatus::NoDirection) {
            out[i] = no_sample(rec);
            continue;
        }
        rec.wo = s.wo[i];
        rec.measure = Measure::SolidAngle;
        if (s.status[i] == SampleStatus::Rejected) {
            out[i] = no_sample(rec);
            continue;
        }
        const bool reflection = s.reflected[i] != 0;
        rec.lobe = reflection ? Lobe::GlossyReflection : Lobe::GlossyTransmission;
        rec.eta = s.eta[i];
        out[i] = {(reflection ? reflectance_ : transmittance_) * s.weight[i], s.pdf[i]};
    }
}

void RoughDielectric::sample_directions_n(const Vector3f& wi, size_t n, const VariateColumns& u, const SampledDirections& out) const {
    const auto normals = batched_normals(wi);
    if (!normals) return BSDF::sample_directions_n(wi, n, u, out);
    thread_local std::vector<uint8_t> reflected;
    reflected.resize(n);
    SampleArrays columns = direction_outputs(out);
    columns.reflected = reflected.data();
    WB_SIMD_CALL(rough_dielectric_sample_n, n, direction_inputs(wi, u), microfacet_params(), *normals, eta_, columns);
    for (size_t i = 0; i < n; ++i) out.lobe[i] = reflected[i] ? Lobe::GlossyReflection : Lobe::GlossyTransmission;
}

std::string RoughDielectric::to_string() const {
    return fmt::format("roughdielectric({}, eta={})", parameters(), eta_);
}

}  // namespace wb
