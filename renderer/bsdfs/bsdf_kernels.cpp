// The BSDF kernels of bsdf_kernels.h on batches of floats.
#include "renderer/core/simd_target.h"
#include "renderer/bsdfs/bsdf_kernels.h"
#include "renderer/bsdfs/fresnel_formulas.h"
#include "renderer/bsdfs/half_vector.h"
#include "renderer/bsdfs/roughconductor_formulas.h"
#include "renderer/bsdfs/roughdielectric_formulas.h"
#include "renderer/warps/beckmann_visible_formulas.h"
#include "renderer/warps/microfacet_formulas.h"
#include "renderer/warps/warp_formulas.h"

namespace wb::simd::WB_SIMD_ISA {
namespace {

using Mask = Floats::batch_bool_type;

Vec3<Floats> gather_vec(size_t first, size_t count, const Vector3f* base, size_t stride_bytes) {
    return {strided(&base->x(), stride_bytes)(first, count), strided(&base->y(), stride_bytes)(first, count),
            strided(&base->z(), stride_bytes)(first, count)};
}

Vec3<Floats> gather_wi(size_t first, size_t count, const BSDFQuery* recs) {
    return gather_vec(first, count, &recs[0].wi, sizeof(BSDFQuery));
}

// The lanes of a sample kernel's SampleInputs: each query's wi or the common
// one, the variates from pairs or from columns.
class InputLanes {
public:
    explicit InputLanes(const SampleInputs& in)
        : in_(in),
          u_lobe_(in.u_lobe, sizeof(float)),
          u_x_(in.u ? &in.u->x() : in.u_x, in.u ? sizeof(Point2f) : sizeof(float)),
          u_y_(in.u ? &in.u->y() : in.u_y, in.u ? sizeof(Point2f) : sizeof(float)) {}

    Vec3<Floats> wi(size_t first, size_t count) const {
        if (in_.recs) return gather_wi(first, count, in_.recs);
        return {Floats(in_.wi.x()), Floats(in_.wi.y()), Floats(in_.wi.z())};
    }
    Vec2<Floats> u(size_t first, size_t count) const { return {u_x_(first, count), u_y_(first, count)}; }
    Floats u_lobe(size_t first, size_t count) const { return u_lobe_(first, count); }

private:
    const SampleInputs& in_;
    StridedLanes<float> u_lobe_, u_x_, u_y_;
};

Floats as_lanes(const Mask& m) { return select(m, Floats(1.0f), Floats(0.0f)); }

Mask solid_angle(size_t first, size_t count, const BSDFQuery* recs) {
    return gather<float>(first, count, [&](size_t i) { return recs[i].measure == Measure::SolidAngle ? 1.0f : 0.0f; }) > Floats(0.5f);
}

void scatter_to(float* out, const Floats& lanes, size_t first, size_t count) {
    if (out) scatter(lanes, first, count, [&](size_t i, float v) { out[i] = v; });
}

// RoughBSDF::sample_normal: the visible normals of the distribution for wi
// (wi.z >= 0), Beckmann's slope CDF normaliser kept from one group to the
// next while wi stays; with sample_visible=false the distribution's normals.
Vec3<Floats> sample_normal(const Vec3<Floats>& wi, const Vec2<Floats>& u, const MicrofacetParams& d,
                           formula::RecentSlopeNormaliser<Doubles>& normaliser) {
    if (!d.visible) return formula::microfacet_sample(u, d.alpha_u, d.alpha_v, d.beckmann);
    return d.beckmann ? formula::beckmann_sample_visible(wi, u, d.alpha_u, d.alpha_v, normaliser)
                      : formula::ggx_sample_visible(wi, u, d.alpha_u, d.alpha_v);
}

Floats D(const Vec3<Floats>& h, const MicrofacetParams& d) { return formula::microfacet_D(h, d.alpha_u, d.alpha_v, d.beckmann); }

// RoughBSDF::normal_pdf: the visible-normal pdf, Beckmann's Lambda(wi) kept
// while wi stays; with sample_visible=false D(m) cos theta_m
// (MicrofacetDistribution::pdf).
Floats normal_pdf(const Vec3<Floats>& wi, const Vec3<Floats>& m, const MicrofacetParams& d,
                  formula::RecentLambdaOfA<Doubles>& lambda_of_wi) {
    if (!d.visible) return select(m.z > Floats(0.0f), D(m, d) * m.z, Floats(0.0f));
    return formula::microfacet_pdf_visible(wi, m, d.alpha_u, d.alpha_v, d.beckmann, lambda_of_wi);
}

// G(wi, wo, h) = G1(wi, h) G1(wo, h) with the G1 eval reports.
Floats G(const Vec3<Floats>& wi, const Vec3<Floats>& wo, const Vec3<Floats>& h, const MicrofacetParams& d) {
    return formula::reported_G1(wi, h, d.alpha_u, d.alpha_v, d.beckmann, d.walter_g1) *
           formula::reported_G1(wo, h, d.alpha_u, d.alpha_v, d.beckmann, d.walter_g1);
}

struct HalfVectorFloats {
    Vec3<Floats> h;
    Floats wi_h, wo_h, projected_sum;
};

// wb::half_vector (half_vector.h's formula in double) for float lanes of wi
// and wo, h and the cosines back in float. The path's eta is 1 where
// `refracted` is false, else eta from outside (wi.z > 0), 1 / eta from inside.
HalfVectorFloats half_vectors(const Vec3<Floats>& wi, const Vec3<Floats>& wo, const Mask& refracted, double eta) {
    const auto [hx, hy, hz, wi_h, wo_h, projected_sum] = in_double(
        [eta](const auto& ix, const auto& iy, const auto& iz, const auto& ox, const auto& oy, const auto& oz, const auto& r) {
            using D = std::decay_t<decltype(ix)>;
            const D path_eta = select(r > D(0.5), select(iz > D(0.0), D(eta), D(1.0 / eta)), D(1.0));
            const formula::HalfVectorLanes<D> hv = formula::half_vector(Vec3<D>{ix, iy, iz}, Vec3<D>{ox, oy, oz}, path_eta);
            return std::array<D, 6>{hv.h.x, hv.h.y, hv.h.z, hv.wi_h, hv.wo_h, hv.projected_sum};
        },
        wi.x, wi.y, wi.z, wo.x, wo.y, wo.z, as_lanes(refracted));
    return {{hx, hy, hz}, wi_h, wo_h, projected_sum};
}

// Writes lane k of group `first` to the arrays (those that are not null).
void store(const SampleArrays& out, size_t first, size_t count, const Vec3<Floats>& wo, const Floats& weight, const Floats& pdf,
           const Mask& has_direction, const Mask& sampled) {
    if (out.wo) {
        scatter(wo.x, first, count, [&](size_t i, float x) { out.wo[i].x() = x; });
        scatter(wo.y, first, count, [&](size_t i, float y) { out.wo[i].y() = y; });
        scatter(wo.z, first, count, [&](size_t i, float z) { out.wo[i].z() = z; });
    }
    store_lanes(out.wo_x, wo.x, first, count);
    store_lanes(out.wo_y, wo.y, first, count);
    store_lanes(out.wo_z, wo.z, first, count);
    store_lanes(out.weight, weight, first, count);
    store_lanes(out.pdf, pdf, first, count);
    if (out.status) {
        const Floats status = select(sampled, Floats(2.0f), select(has_direction, Floats(1.0f), Floats(0.0f)));
        scatter(status, first, count, [&](size_t i, float s) { out.status[i] = SampleStatus(int(s)); });
    }
    if (out.sampled) scatter(as_lanes(sampled), first, count, [&](size_t i, float s) { out.sampled[i] = s != 0.0f; });
}

// The uniform constants of RoughDielectric, rounded as it rounds them: eta_i /
// eta_t in float; the path's eta (double) and eta^2 in float; and Fresnel.
struct Interface {
    explicit Interface(float eta_)
        : eta(eta_),
          eta_ti_outside(1.0f / eta_),
          eta_ti_inside(eta_),
          path_eta_outside(static_cast<float>(double(eta_))),
          path_eta_inside(static_cast<float>(1.0 / double(eta_))),
          eta2_outside(static_cast<float>(double(eta_) * double(eta_))),
          eta2_inside(static_cast<float>((1.0 / double(eta_)) * (1.0 / double(eta_)))) {}

    // fresnel_dielectric(cos_i, eta): F and the signed cos_t.
    std::array<Floats, 2> fresnel(const Floats& cos_i) const {
        const double e = eta;
        return in_double([e](const auto& c) { return formula::fresnel_dielectric(c, e); }, cos_i);
    }

    float eta;
    Floats eta_ti_outside, eta_ti_inside, path_eta_outside, path_eta_inside, eta2_outside, eta2_inside;
};

// RoughDielectric::Geometry of a (wi, wo) pair: the lobe of wi.z wo.z, the
// half vector of the path's eta, whether a microfacet connects them, and the
// lobe's Fresnel factor.
struct DielectricPair {
    DielectricPair(const Vec3<Floats>& wi, const Vec3<Floats>& wo, const Interface& ior) {
        const Floats zero(0.0f), cos_i = wi.z, cos_o = wo.z;
        reflection = cos_i * cos_o > zero;
        hv = half_vectors(wi, wo, !reflection, double(ior.eta));
        connected = !(cos_i == zero) && !(cos_o == zero) && !(hv.h.z <= zero) && !(hv.wi_h * cos_i <= zero) &&
                    !(hv.wo_h * cos_o <= zero);
        path_eta = select(cos_i > zero, ior.path_eta_outside, ior.path_eta_inside);
        eta2 = select(cos_i > zero, ior.eta2_outside, ior.eta2_inside);
        fresnel = select(reflection, std::get<0>(ior.fresnel(hv.wi_h)), formula::fresnel_transmittance_pair(hv.wi_h, hv.wo_h, path_eta));
        cos_io = abs(cos_i * cos_o);
    }
    // RoughDielectric::density
    Floats density(const Floats& pdf_m) const {
        return select(reflection, formula::reflection_density(fresnel, pdf_m, hv.wo_h),
                      fresnel * pdf_m * formula::refraction_jacobian(eta2, hv.wo_h, hv.projected_sum));
    }
    // RoughDielectric::value without the colour, from D G.
    Floats value(const Floats& dg) const {
        return select(reflection, formula::reflection_value(fresnel, dg, cos_io),
                      formula::refraction_value(fresnel, dg, hv.wi_h, hv.wo_h, cos_io, hv.projected_sum));
    }

    Mask reflection, connected;
    HalfVectorFloats hv;
    Floats path_eta, eta2, fresnel, cos_io;
};

// NoriMicrofacet::eval's specular term and pdf at (wi, wo), 0 unless `above`.
struct NoriTerms {
    Floats specular, pdf;
};
NoriTerms nori_terms(const Vec3<Floats>& wi, const Vec3<Floats>& wo, const Mask& above, float alpha, const Interface& ior, float ks) {
    const Floats zero(0.0f), k(ks);
    const HalfVectorFloats hv = half_vectors(wi, wo, Mask(false), 1.0);
    const Vec3<Floats>& h = hv.h;
    const Floats D = formula::beckmann_D(h, alpha, alpha);
    const Floats G = formula::beckmann_walter_G1(wi, h, alpha, alpha) * formula::beckmann_walter_G1(wo, h, alpha, alpha);
    const Floats specular = k * D * std::get<0>(ior.fresnel(dot(wi, h))) * G / (Floats(4.0f) * wi.z * wo.z);
    // Reflection Jacobian J_h = 1 / (4 h.wo) (Walter et al. 2007, eq. 14); D(h) cos(theta_h) the normal's density.
    const Floats normal_pdf = select(h.z > zero, D * h.z, zero);
    const Floats specular_pdf = select(hv.wo_h > zero, k * normal_pdf / (Floats(4.0f) * hv.wo_h), zero);
    const Floats pdf = specular_pdf + (Floats(1.0f) - k) * select(wo.z > zero, wo.z * Floats(InvPi), zero);
    return {select(above, specular, zero), select(above, pdf, zero)};
}

}  // namespace

void nori_microfacet_sample_n(size_t n, const SampleInputs& in, float alpha, float eta, float ks, const SampleArrays& out) {
    const Interface ior(eta);
    const InputLanes lanes(in);
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> wi = lanes.wi(first, count);
        const Vec2<Floats> v = lanes.u(first, count);
        const Floats zero(0.0f);
        // NoriMicrofacet::sample: the lobe by u_lobe, then the mixture's pdf and f at wo.
        const Mask has_direction = !(wi.z <= zero);
        const Mask specular = lanes.u_lobe(first, count) < Floats(ks);
        const Vec3<Floats> wo = select(specular, formula::reflect(wi, formula::microfacet_sample(v, alpha, alpha, true)),
                                       warp::formula::square_to_cosine_hemisphere(v));
        const Mask above = has_direction && !(wo.z <= zero);
        const NoriTerms terms = nori_terms(wi, wo, above && wo.z > zero, alpha, ior, ks);
        store(out, first, count, wo, zero, terms.pdf, has_direction, above && terms.pdf > zero);
        scatter_to(out.specular, terms.specular, first, count);
        scatter(as_lanes(specular), first, count, [&](size_t i, float r) { out.reflected[i] = r != 0.0f; });
    });
}

void nori_microfacet_eval_pdf_n(size_t n, const BSDFQuery* recs, float alpha, float eta, float ks, float* specular, float* pdf) {
    const Interface ior(eta);
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> wi = gather_wi(first, count, recs);
        const Vec3<Floats> wo = gather_vec(first, count, &recs[0].wo, sizeof(BSDFQuery));
        const Mask above = solid_angle(first, count, recs) && wi.z > Floats(0.0f) && wo.z > Floats(0.0f);
        const NoriTerms terms = nori_terms(wi, wo, above, alpha, ior, ks);
        scatter_to(specular, terms.specular, first, count);
        scatter_to(pdf, terms.pdf, first, count);
    });
}

void rough_conductor_sample_n(size_t n, const SampleInputs& in, const MicrofacetParams& d, const SampleArrays& out) {
    formula::RecentSlopeNormaliser<Doubles> normaliser;
    formula::RecentLambdaOfA<Doubles> lambda_of_wi;
    const InputLanes lanes(in);
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> wi = lanes.wi(first, count);
        const Floats zero(0.0f);
        // RoughConductor::sample, step by step, its tests written as it
        // writes them (a NaN passes `x <= 0` tests and fails `x > 0` ones).
        const Vec3<Floats> m = sample_normal(wi, lanes.u(first, count), d, normaliser);
        const Mask has_direction = !(wi.z <= zero) && !(dot(wi, m) <= zero);
        const Vec3<Floats> wo = formula::reflect(wi, m);
        const HalfVectorFloats hv = half_vectors(wi, wo, Mask(false), 1.0);
        const Floats pdf_h = normal_pdf(wi, hv.h, d, lambda_of_wi);
        const Mask sampled = has_direction && !(wo.z <= zero) && hv.wo_h > zero && pdf_h > zero;
        const Floats weight = out.weight ? formula::conductor_weight(D(hv.h, d), G(wi, wo, hv.h, d), hv.wo_h, wi.z, pdf_h) : zero;
        store(out, first, count, wo, weight, formula::conductor_pdf(pdf_h, hv.wo_h), has_direction, sampled);
    });
}

void rough_conductor_eval_pdf_n(size_t n, const BSDFQuery* recs, const MicrofacetParams& d, float* value, float* pdf) {
    formula::RecentLambdaOfA<Doubles> lambda_of_wi;
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> wi = gather_wi(first, count, recs);
        const Vec3<Floats> wo = gather_vec(first, count, &recs[0].wo, sizeof(BSDFQuery));
        const Floats zero(0.0f);
        // RoughConductor::eval and pdf: solid_angle_above(), then the half vector.
        const Mask above = solid_angle(first, count, recs) && wi.z > zero && wo.z > zero;
        const HalfVectorFloats hv = half_vectors(wi, wo, Mask(false), 1.0);
        if (value) scatter_to(value, select(above, D(hv.h, d) * G(wi, wo, hv.h, d) / (Floats(4.0f) * wi.z * wo.z), zero), first, count);
        if (pdf)
            scatter_to(pdf, select(above && hv.wo_h > zero, formula::conductor_pdf(normal_pdf(wi, hv.h, d, lambda_of_wi), hv.wo_h), zero), first,
                       count);
    });
}

void rough_dielectric_eval_pdf_n(size_t n, const BSDFQuery* recs, const MicrofacetParams& d, const MicrofacetParams& normals,
                                 float eta, float* value, float* pdf) {
    const Interface ior(eta);
    formula::RecentLambdaOfA<Doubles> lambda_of_wi;
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> wi = gather_wi(first, count, recs);
        const Vec3<Floats> wo = gather_vec(first, count, &recs[0].wo, sizeof(BSDFQuery));
        const Floats zero(0.0f);
        // RoughDielectric::geometry(rec, g), then value() and density().
        const DielectricPair pair(wi, wo, ior);
        const Mask valid = solid_angle(first, count, recs) && pair.connected;
        if (value) scatter_to(value, select(valid, pair.value(D(pair.hv.h, d) * G(wi, wo, pair.hv.h, d)), zero), first, count);
        if (pdf) scatter_to(pdf, select(valid, pair.density(normal_pdf(select(wi.z < zero, -wi, wi), pair.hv.h, normals, lambda_of_wi)), zero), first, count);
    });
}

void rough_dielectric_sample_n(size_t n, const SampleInputs& in, const MicrofacetParams& d, const MicrofacetParams& normals, float eta,
                               const SampleArrays& out) {
    const Interface ior(eta);
    formula::RecentSlopeNormaliser<Doubles> normaliser;
    formula::RecentLambdaOfA<Doubles> lambda_of_wi;
    const InputLanes lanes(in);
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const Vec3<Floats> wi = lanes.wi(first, count);
        const Floats u_l = lanes.u_lobe(first, count);
        const Floats zero(0.0f), one(1.0f), cos_i = wi.z;
        // RoughDielectric::sample, step by step, its tests written as it writes them.
        const Vec3<Floats> upper = select(cos_i < zero, -wi, wi);
        const Vec3<Floats> m = sample_normal(upper, lanes.u(first, count), normals, normaliser);
        const Floats wi_m = dot(wi, m);
        const Mask has_direction = !(cos_i == zero) && !(wi_m * cos_i <= zero);
        // The lobe is chosen only now that F(wi.m) is known.
        const auto [f_m, cos_t] = ior.fresnel(wi_m);
        const Mask reflection = u_l < f_m;
        const Floats eta_ti = select(wi_m >= zero, ior.eta_ti_outside, ior.eta_ti_inside);
        const Vec3<Floats> wo = select(reflection, formula::reflect(wi, m), normalized(formula::refract(wi, m, cos_t, eta_ti)));
        const Floats cos_o = wo.z;
        const Mask right_side = (reflection && cos_i * cos_o > zero) || (!reflection && cos_i * cos_o < zero);
        // RoughDielectric::geometry at the half-vector of the float wo.
        const DielectricPair pair(wi, wo, ior);
        const Floats pdf_m = normal_pdf(upper, pair.hv.h, normals, lambda_of_wi);
        const Floats pdf = pair.density(pdf_m);
        const Mask sampled = has_direction && right_side && pair.connected && pdf > zero && pdf_m > zero;
        const HalfVectorFloats& hv = pair.hv;
        const Floats eta2 = pair.eta2, path_eta = pair.path_eta;
        const Floats weight = out.weight ? formula::dielectric_weight(D(hv.h, d), G(wi, wo, hv.h, d), cos_i, pdf_m,
                                                                      select(reflection, hv.wo_h, hv.wi_h), select(reflection, one, eta2))
                                         : zero;
        store(out, first, count, wo, weight, pdf, has_direction, sampled);
        store_lanes(out.eta, select(reflection, one, path_eta), first, count);
        scatter(as_lanes(reflection), first, count, [&](size_t i, float r) { out.reflected[i] = r != 0.0f; });
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
