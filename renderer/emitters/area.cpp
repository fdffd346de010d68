#include "renderer/emitters/area.h"

#include "renderer/shapes/shape.h"

namespace wb {

AreaEmitter::AreaEmitter(const Shape& shape, const Color3f& radiance) : directions_(shape), radiance_(radiance) {}

Color3f AreaEmitter::emitted(const EmitterQuery& q) const {
    // One-sided: only light leaving toward the normal's side reaches ref.
    return q.n.dot(q.wi) < 0.0f ? radiance_ : Color3f::Zero();
}

Color3f AreaEmitter::eval(const EmitterQuery& q) const { return emitted(q); }

EmitterSample AreaEmitter::sample(EmitterQuery& q, const Point2f& u) const {
    const float pdf = directions_.sample(q, u);
    if (!(pdf > 0.0f) || !std::isfinite(pdf)) return {};
    return {emitted(q) / pdf, pdf};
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
