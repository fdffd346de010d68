// A BSDF given as three vectorised callbacks: what the Python module's
// check_bsdf() and warpbench.mitsuba wrap a Python (or Mitsuba) BSDF in, so
// that the checks of `warpbench check` run on it unchanged.
//
// The callbacks take whole batches (the checks query in batches: chi2's
// sampling chunks and cubature, consistency and stability), never one
// direction at a time. Conventions are those of renderer/bsdfs/bsdf.h; what
// a callback cannot say is derived here: eta from the side wo is on (the
// relative IOR of the refraction, 1 for reflection), and the lobe from that
// side and the optional mixture component. Dirac lobes are not supported
// (every sample is a solid-angle sample).
#pragma once

#include "renderer/bsdfs/bsdf.h"

#include <functional>
#include <string>
#include <vector>

namespace wb::checks {

// One batch of n samples to draw: inputs wi, u_lobe, u; outputs wo, weight
// (eval |cos theta_o| / pdf), pdf (0: no sample), and optionally eta (NaN:
// derive it) and component (which lobe of a mixture drew it; 0 for the
// first, used only to tell lobes apart).
struct SampleBatch {
    size_t n = 0;
    const Vector3f* wi = nullptr;
    const float* u_lobe = nullptr;
    const Point2f* u = nullptr;
    Vector3f* wo = nullptr;
    Color3f* weight = nullptr;
    float* pdf = nullptr;
    float* eta = nullptr;
    int* component = nullptr;
};

struct BsdfCallbacks {
    std::function<void(SampleBatch& batch)> sample;
    // f(wi, wo) without the cosine, and the solid-angle density of wo.
    std::function<void(size_t n, const Vector3f* wi, const Vector3f* wo, Color3f* out)> eval;
    std::function<void(size_t n, const Vector3f* wi, const Vector3f* wo, float* out)> pdf;
    std::string name = "callbacks";
    bool transmissive = false;
    float int_ior = 1.5f, ext_ior = 1.0f;  // for eta of refracted samples
};

class CallbackBSDF final : public BSDF {
public:
    explicit CallbackBSDF(BsdfCallbacks callbacks) : callbacks_(std::move(callbacks)) {}

    Color3f eval(const BSDFQuery& rec) const override;
    float pdf(const BSDFQuery& rec) const override;
    BSDFSample sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const override;

    void eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const override;
    void pdf_n(size_t n, const BSDFQuery* recs, float* out) const override;
    void sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const override;

    bool has_transmission() const override { return callbacks_.transmissive; }
    std::string to_string() const override { return callbacks_.name; }

private:
    BsdfCallbacks callbacks_;
};

}  // namespace wb::checks
