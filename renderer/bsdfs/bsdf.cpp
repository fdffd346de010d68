#include "renderer/bsdfs/bsdf.h"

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

}  // namespace wb
