// Rough dielectric interface after Walter et al. 2007, "Microfacet Models
// for Refraction through Rough Surfaces" (Mitsuba `roughdielectric`).
//
// Reflection or refraction is chosen with probability F(wi.m) after the
// normal m is sampled, using u_lobe. Light may arrive from either side
// (wi.z < 0 is inside: the roles of the IORs swap); total internal
// reflection sends all energy to reflection. Transport mode is radiance:
// refraction is scaled by 1/eta^2 like the smooth dielectric.
// Without visible normals, m is drawn from a widened lobe
// alpha_s = (1.2 - 0.2 sqrt|cos_i|) alpha (Walter et al. 2007, sec. 5.3),
// consistently in sample() and pdf(). IOR exactly 1 is a pass-through
// (Dirac transmission wo = -wi with weight 1).
#pragma once

#include "renderer/bsdfs/half_vector.h"
#include "renderer/bsdfs/rough_bsdf.h"

#include <optional>

namespace wb {

class RoughDielectric : public RoughBSDF {
public:
    explicit RoughDielectric(const SceneNode& node);

    Color3f eval(const BSDFQuery& rec) const override;
    float pdf(const BSDFQuery& rec) const override;
    BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const override;
    // SIMD batches (bsdf_kernels.h) as RoughConductor's, eta != 1.
    void eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const override;
    void pdf_n(size_t n, const BSDFQuery* recs, float* out) const override;
    void sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const override;
    void sample_directions_n(const Vector3f& wi, size_t n, const VariateColumns& u, const SampledDirections& out) const override;
    bool is_delta() const override { return index_matched_; }
    bool has_transmission() const override { return true; }
    std::string to_string() const override;

    float eta() const { return eta_; }

protected:
    Vector3f sample_normal(const Vector3f& wi, const Point2f& u) const override;
    float normal_pdf(const Vector3f& wi, const Vector3f& m) const override;

    // eta_t / eta_i for light leaving along wi's side towards the other
    // (cos_theta_i < 0: from inside, so 1/eta), in double (half_vector.h):
    // what eval() and pdf() use. sample() refracts with refraction_eta().
    virtual double relative_eta(float cos_theta_i) const { return refraction_eta(cos_theta_i); }
    // Generalised half-vector, Walter et al. 2007 eq. 16: h ∝ wi + eta wo
    // (eta = 1 for reflection), on the +z side, with its cosines. What
    // eval() and pdf() use; sample() always takes wb::half_vector.
    virtual HalfVector half_vector(const Vector3f& wi, const Vector3f& wo, double eta) const;
    // dω_h / dω_o of refraction, Walter et al. 2007 eq. 17 divided by eta_i^2:
    // eta^2 |wo.h| / (wi.h + eta wo.h)^2.
    virtual float refraction_jacobian(const HalfVector& hv, double eta) const;

private:
    double refraction_eta(float cos_theta_i) const { return cos_theta_i > 0.0f ? double(eta_) : 1.0 / double(eta_); }
    // The sampling distribution of m: alpha widened unless visible normals are used.
    MicrofacetDistribution sampling_distribution(const Vector3f& wi) const;
    // The kernels' distribution of normals for these queries (sample_n,
    // pdf_n), or none: the one-query loop.
    std::optional<MicrofacetParams> batched_normals(size_t n, const BSDFQuery* recs) const;
    // The same for queries that all have this wi.
    std::optional<MicrofacetParams> batched_normals(const Vector3f& wi) const;
    struct Geometry;
    // The configuration of (wi, wo) for a given path eta and half-vector;
    // false when no microfacet can connect them.
    bool geometry(const BSDFQuery& rec, double eta, const HalfVector& hv, Geometry& g) const;
    // Same, with eta and h from the (overridable) formulas eval and pdf use.
    bool geometry(const BSDFQuery& rec, Geometry& g) const;
    Color3f value(const BSDFQuery& rec, const Geometry& g) const;
    // The pdf of wo given the density pdf_m of the microfacet normal g.hv.h.
    float density(const Geometry& g, float pdf_m) const;
    Color3f pass_through_eval(const BSDFQuery& rec) const;

    float eta_;  // int_ior / ext_ior
    bool index_matched_;
    Color3f reflectance_, transmittance_;
};

}  // namespace wb
