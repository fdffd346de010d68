#include "renderer/emitters/area.h"

#include "renderer/core/one_lane.h"
#include "renderer/emitters/area_emission_formulas.h"
#include "renderer/emitters/area_emission_kernels.h"

#include "renderer/shapes/shape.h"

#include <vector>

namespace wb {

AreaEmitter::AreaEmitter(const Shape& shape, const Color3f& radiance) : directions_(shape), radiance_(radiance) {}

Color3f AreaEmitter::emitted(const EmitterQuery& q) const {
    const auto L = area_emission::emitted(simd::one_lane(q.n), simd::one_lane(q.wi), simd::one_lane(radiance_));
    return {L.x, L.y, L.z};
}

Color3f AreaEmitter::eval(const EmitterQuery& q) const { return emitted(q); }

EmitterSample AreaEmitter::sampled(const EmitterQuery& q, float pdf) const {
    const auto s = area_emission::sampled(simd::one_lane(q.n), simd::one_lane(q.wi), pdf, simd::one_lane(radiance_));
    return {Color3f(s.weight.x, s.weight.y, s.weight.z), s.pdf};
}

EmitterSample AreaEmitter::sample(EmitterQuery& q, const Point2f& u) const { return sampled(q, directions_.sample(q, u)); }

void AreaEmitter::sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const {
    thread_local std::vector<float> pdf;
    pdf.resize(n);
    directions_.sample_n(n, q, u, pdf.data());
    if (n == 1) out[0] = sampled(q[0], pdf[0]);  // the renderer's one sample: no batch to fill
    else WB_SIMD_CALL(area_emission_samples_n, n, q, pdf.data(), radiance_, out);
}

// A query without a point on the emitter (a ray that missed it, an
// EmitterQuery::escaped) has no density: sample() never produces it.
float AreaEmitter::pdf(const EmitterQuery& q) const {
    return std::isfinite(q.distance) ? directions_.pdf(q) : 0.0f;
}

// Lambertian emission: pi L per unit area (Nori's and Mitsuba's convention).
float AreaEmitter::power() const { return Pi * directions_.shape().area() * luminance(radiance_); }

std::string AreaEmitter::to_string() const {
    return fmt::format("AreaEmitter[radiance ({}, {}, {}) on {}]", radiance_.x(), radiance_.y(), radiance_.z(),
                       directions_.shape().to_string());
}

}  // namespace wb
