#include "validation/checks/callback_bsdf.h"

#include <cmath>

namespace wb::checks {
namespace {

struct Directions {
    std::vector<Vector3f> wi, wo;
};

Directions directions_of(size_t n, const BSDFQuery* recs) {
    Directions d;
    d.wi.reserve(n);
    d.wo.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        d.wi.push_back(recs[i].wi);
        d.wo.push_back(recs[i].wo);
    }
    return d;
}

}  // namespace

// Empty batches (a check with nothing left to evaluate) never reach the
// callbacks: array code need not handle n = 0 (Mitsuba's does not).
void CallbackBSDF::eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const {
    if (n == 0) return;
    const Directions d = directions_of(n, recs);
    callbacks_.eval(n, d.wi.data(), d.wo.data(), out);
    // Only the solid-angle measure has a density; Dirac queries get nothing.
    for (size_t i = 0; i < n; ++i)
        if (recs[i].measure != Measure::SolidAngle) out[i] = Color3f::Zero();
}

void CallbackBSDF::pdf_n(size_t n, const BSDFQuery* recs, float* out) const {
    if (n == 0) return;
    const Directions d = directions_of(n, recs);
    callbacks_.pdf(n, d.wi.data(), d.wo.data(), out);
    for (size_t i = 0; i < n; ++i)
        if (recs[i].measure != Measure::SolidAngle) out[i] = 0;
}

void CallbackBSDF::sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const {
    if (n == 0) return;
    std::vector<Vector3f> wi(n), wo(n, Vector3f::Zero());
    std::vector<Color3f> weight(n, Color3f::Zero());
    std::vector<float> pdf(n, 0.0f), eta(n, NAN);
    std::vector<int> component(n, 0);
    for (size_t i = 0; i < n; ++i) wi[i] = recs[i].wi;
    SampleBatch batch{n, wi.data(), u_lobe, u, wo.data(), weight.data(), pdf.data(), eta.data(), component.data()};
    callbacks_.sample(batch);
    for (size_t i = 0; i < n; ++i) {
        BSDFQuery& rec = recs[i];
        rec.wo = wo[i];
        rec.measure = Measure::SolidAngle;
        const bool refracted = rec.wi.z() * rec.wo.z() < 0;
        // eta_t / eta_i along the path: entering (wi outside) int / ext.
        const float entering = rec.wi.z() > 0 ? callbacks_.int_ior / callbacks_.ext_ior : callbacks_.ext_ior / callbacks_.int_ior;
        rec.eta = std::isnan(eta[i]) ? (refracted ? entering : 1.0f) : eta[i];
        rec.lobe = refracted ? Lobe::GlossyTransmission : component[i] == 0 ? Lobe::GlossyReflection : Lobe::DiffuseReflection;
        out[i] = {weight[i], pdf[i]};
    }
}

Color3f CallbackBSDF::eval(const BSDFQuery& rec) const {
    Color3f f;
    eval_n(1, &rec, &f);
    return f;
}

float CallbackBSDF::pdf(const BSDFQuery& rec) const {
    float p = 0;
    pdf_n(1, &rec, &p);
    return p;
}

BSDFSample CallbackBSDF::sample(BSDFQuery& rec, float u_lobe, const Point2f& u) const {
    BSDFSample s;
    sample_n(1, &rec, &u_lobe, &u, &s);
    return s;
}

}  // namespace wb::checks
