#include "renderer/bsdfs/dielectric.h"

#include "renderer/bsdfs/bsdf_params.h"
#include "renderer/bsdfs/fresnel.h"
#include "renderer/bsdfs/ior.h"
#include "renderer/bsdfs/shading.h"

namespace wb {
namespace {

// Refraction about +z (shading.h's refract with m = z).
Vector3f refract_z(const Vector3f& wi, const FresnelResult& fr) {
    return {-fr.eta_ti * wi.x(), -fr.eta_ti * wi.y(), fr.cos_theta_t};
}

}  // namespace

SmoothDielectric::SmoothDielectric(const SceneNode& node)
    : eta_(read_ior(node.props, "int_ior", 1.5046f) / read_ior(node.props, "ext_ior", 1.000277f)),
      reflectance_(read_albedo(node.props, "specular_reflectance", Color3f::Ones())),
      transmittance_(read_albedo(node.props, "specular_transmittance", Color3f::Ones())) {}

SmoothDielectric::Lobes SmoothDielectric::evaluate(const BSDFQuery& rec) const {
    const float cos_i = rec.wi.z(), cos_o = rec.wo.z();
    if (rec.measure != Measure::Discrete || cos_i == 0.0f || cos_o == 0.0f) return {};
    const FresnelResult fr = fresnel_dielectric(cos_i, eta_);
    // Dirac lobes reported as coefficients c with c |cos_o| / pdf = weight.
    if (cos_i * cos_o > 0.0f) {
        if (!matches_delta(rec.wo, reflect_z(rec.wi))) return {};
        return {reflectance_ * fr.reflectance / std::abs(cos_o), fr.reflectance};
    }
    if (!matches_delta(rec.wo, refract_z(rec.wi, fr))) return {};
    // Radiance crossing into the denser medium is compressed: (eta_i / eta_t)^2.
    const float t = 1.0f - fr.reflectance;
    return {transmittance_ * (t * sqr(fr.eta_ti) / std::abs(cos_o)), t};
}

Color3f SmoothDielectric::eval(const BSDFQuery& rec) const { return evaluate(rec).value; }
float SmoothDielectric::pdf(const BSDFQuery& rec) const { return evaluate(rec).pdf; }

BSDFSample SmoothDielectric::sample(BSDFQuery& rec, float u_lobe, const Point2f&) const {
    const float cos_i = rec.wi.z();
    // On the horizon no light enters the surface: nothing to sample.
    if (cos_i == 0.0f) return no_sample(rec);
    const FresnelResult fr = fresnel_dielectric(cos_i, eta_);
    rec.measure = Measure::Discrete;
    if (u_lobe < fr.reflectance) {
        rec.wo = reflect_z(rec.wi);
        rec.lobe = Lobe::SpecularReflection;
        rec.eta = 1.0f;
        return {reflectance_, fr.reflectance};
    }
    rec.wo = refract_z(rec.wi, fr);
    rec.lobe = Lobe::SpecularTransmission;
    rec.eta = fr.eta_it;
    return {transmittance_ * sqr(fr.eta_ti), 1.0f - fr.reflectance};
}

std::string SmoothDielectric::to_string() const { return fmt::format("dielectric(eta={})", eta_); }

}  // namespace wb
