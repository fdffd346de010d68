// The BSDF interface.
//
// Conventions (shared by Nori and Mitsuba): all directions are unit vectors in
// the local shading frame (normal = +z) and point away from the surface.
// `wi` is the direction the query comes from (towards the camera in a path
// tracer), `wo` the direction that is sampled or evaluated. eval() returns
// f(wi, wo) without the cosine foreshortening term.
//
// Sampling takes its random numbers as arguments: no hidden sampler inside a
// BSDF, so the validation engine controls every variate. A BSDF that must make
// a discrete choice only after it knows a continuous quantity (Walter et al.
// 2007 choose reflection vs refraction with probability F(wi.m) after
// sampling the microfacet normal m) uses `u_lobe` for that choice: it is
// independent of `u` and may be consumed at any point during sampling.
//
// Dirac lobes (mirror, smooth dielectric) answer eval() and pdf() only for
// Measure::Discrete and the lobe's own direction: pdf() is the discrete
// probability of the lobe and eval() the coefficient c with
// c |cos theta_o| / pdf = sample weight (so the consistency check reads the
// same for both measures).
//
// Transport mode is radiance: refraction scales the weight by 1/eta^2
// (eta = rec.eta = eta_t / eta_i), so eval satisfies f(wi, wo) eta^2 =
// f(wo, wi), and white-furnace sums are <= 1 only after multiplying each
// weight by eta^2. Reflective BSDFs are one-sided (black for wi.z <= 0;
// wrap them in `twosided`); every BSDF returns a failed sample (weight and
// pdf 0) for wi exactly on the horizon.
#pragma once

#include "renderer/core/color.h"
#include "renderer/core/frame.h"

#include <cstddef>
#include <memory>
#include <string>

namespace wb {

enum class Measure : uint8_t { SolidAngle, Discrete };

enum class Lobe : uint8_t {
    None,
    DiffuseReflection,
    GlossyReflection,
    GlossyTransmission,
    SpecularReflection,
    SpecularTransmission,
};

const char* to_string(Lobe lobe);

struct BSDFQuery {
    Vector3f wi{0, 0, 1};
    Vector3f wo{0, 0, 1};
    // Relative index of refraction along the sampled path: eta_t / eta_i for a
    // refraction, 1 for a reflection.
    float eta = 1.0f;
    Measure measure = Measure::SolidAngle;
    Lobe lobe = Lobe::None;

    BSDFQuery() = default;
    explicit BSDFQuery(const Vector3f& wi_) : wi(wi_) {}
    BSDFQuery(const Vector3f& wi_, const Vector3f& wo_, Measure m = Measure::SolidAngle) : wi(wi_), wo(wo_), measure(m) {}

    // A solid-angle query with wi and wo both above the surface: the only
    // kind a one-sided reflecting lobe answers with non-zero f and pdf.
    bool solid_angle_above() const { return measure == Measure::SolidAngle && wi.z() > 0.0f && wo.z() > 0.0f; }
};

struct BSDFSample {
    // eval * |cos theta_o| / pdf for solid-angle lobes; the discrete weight
    // (e.g. F / P(reflection)) for delta lobes; zero when sampling failed.
    Color3f weight = Color3f::Zero();
    // Density of wo (solid angle), or the discrete probability of the chosen
    // delta lobe. Zero when sampling failed.
    float pdf = 0.0f;
};

// The variates of n samples as columns: u_lobe (null for a routine without
// one), then u = (x, y).
struct VariateColumns {
    const float* u_lobe = nullptr;
    const float* x = nullptr;
    const float* y = nullptr;
};

// What n samples of one wi gave, as columns (BSDF::sample_directions_n): wo,
// whether it has a solid-angle density there (sampled, pdf > 0, measure
// SolidAngle; else wo is unspecified) and the lobe that drew it.
struct SampledDirections {
    float* x;
    float* y;
    float* z;
    uint8_t* sampled;
    Lobe* lobe;
};

class BSDF {
public:
    virtual ~BSDF() = default;

    // f(wi, wo) for rec.measure; delta lobes answer only when rec.measure is
    // Discrete and wo is the lobe's direction.
    virtual Color3f eval(const BSDFQuery& rec) const = 0;
    // Density with which sample() would produce rec.wo, in rec.measure.
    virtual float pdf(const BSDFQuery& rec) const = 0;
    // Samples rec.wo given rec.wi; fills wo, eta, measure and lobe.
    virtual BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const = 0;

    // The same for n independent queries. The defaults call the forms above;
    // a BSDF whose code is faster on arrays (a plugin's batched entry points,
    // a numpy callback) overrides them, and the chi2 tests call these.
    virtual void eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const;
    virtual void pdf_n(size_t n, const BSDFQuery* recs, float* out) const;
    virtual void sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const;
    // sample_n's directions for n queries of one wi (the checks' chi2 tests,
    // which bin wo and nothing else): by default through sample_n; the SIMD
    // BSDFs run their kernels on columns, without the weights.
    virtual void sample_directions_n(const Vector3f& wi, size_t n, const VariateColumns& u, const SampledDirections& out) const;

    // True when every lobe is a Dirac delta (mirror, smooth dielectric).
    virtual bool is_delta() const { return false; }
    // True when some lobe transmits (wo may be on the other side of wi).
    virtual bool has_transmission() const { return false; }
    // Short human-readable description with its parameters.
    virtual std::string to_string() const = 0;
};

}  // namespace wb
