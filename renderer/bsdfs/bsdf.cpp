#include "renderer/bsdfs/bsdf.h"

#include <vector>

namespace wb {

const char* to_string(Lobe lobe) {
    switch (lobe) {
        case Lobe::None: return "none";
        case Lobe::DiffuseReflection: return "diffuse reflection";
        case Lobe::GlossyReflection: return "glossy reflection";
        case Lobe::GlossyTransmission: return "glossy transmission";
        case Lobe::SpecularReflection: return "specular reflection";
        case Lobe::SpecularTransmission: return "specular transmission";
    }
    return "?";
}

void BSDF::eval_n(size_t n, const BSDFQuery* recs, Color3f* out) const {
    for (size_t i = 0; i < n; ++i) out[i] = eval(recs[i]);
}

void BSDF::pdf_n(size_t n, const BSDFQuery* recs, float* out) const {
    for (size_t i = 0; i < n; ++i) out[i] = pdf(recs[i]);
}

void BSDF::sample_n(size_t n, BSDFQuery* recs, const float* u_lobe, const Point2f* u, BSDFSample* out) const {
    for (size_t i = 0; i < n; ++i) out[i] = sample(recs[i], u_lobe[i], u[i]);
}

void BSDF::sample_directions_n(const Vector3f& wi, size_t n, const VariateColumns& u, const SampledDirections& out) const {
    // Buffers kept per thread: allocated per batch, the queries (150 kB)
    // were mapped and unmapped by malloc each time, a tenth of a chi2 test.
    thread_local std::vector<BSDFQuery> recs;
    thread_local std::vector<float> u_lobe;
    thread_local std::vector<Point2f> u_pairs;
    thread_local std::vector<BSDFSample> samples;
    recs.assign(n, BSDFQuery(wi));
    u_lobe.assign(n, 0.0f);
    u_pairs.resize(n);
    samples.resize(n);
    for (size_t i = 0; i < n; ++i) {
        if (u.u_lobe) u_lobe[i] = u.u_lobe[i];
        u_pairs[i] = {u.x[i], u.y[i]};
    }
    sample_n(n, recs.data(), u_lobe.data(), u_pairs.data(), samples.data());
    for (size_t i = 0; i < n; ++i) {
        out.x[i] = recs[i].wo.x();
        out.y[i] = recs[i].wo.y();
        out.z[i] = recs[i].wo.z();
        out.sampled[i] = samples[i].pdf > 0 && recs[i].measure == Measure::SolidAngle;
        out.lobe[i] = recs[i].lobe;
    }
}

}  // namespace wb
