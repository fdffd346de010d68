#include "renderer/emitters/area.h"

#include "renderer/shapes/shape.h"

#include <vector>

namespace wb {

AreaEmitter::AreaEmitter(const Shape& shape, const Color3f& radiance) : directions_(shape), radiance_(radiance) {}

Color3f AreaEmitter::emitted(const EmitterQuery& q) const {
    // One-sided: only light leaving toward the normal's side reaches ref.
    return q.n.dot(q.wi) < 0.0f ? radiance_ : Color3f::Zero();
}

Color3f AreaEmitter::eval(const EmitterQuery& q) const { return emitted(q); }

EmitterSample AreaEmitter::sampled(const EmitterQuery& q, float pdf) const {
    if (!(pdf > 0.0f) || !std::isfinite(pdf)) return {};
    return {emitted(q) / pdf, pdf};
}

EmitterSample AreaEmitter::sample(EmitterQuery& q, const Point2f& u) const { return sampled(q, directions_.sample(q, u)); }

void AreaEmitter::sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const {
    thread_local std::vector<float> pdf;
    pdf.resize(n);
    directions_.sample_n(n, q, u, pdf.data());
    for (size_t i = 0; i < n; ++i) out[i] = sampled(q[i], pdf[i]);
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
