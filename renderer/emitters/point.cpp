#include "renderer/emitters/point.h"

namespace wb {

PointEmitter::PointEmitter(const Point3f& position, const Color3f& intensity)
    : position_(position), intensity_(intensity) {}

// Irradiance falls off with the inverse square of the distance: E = I / d^2.
EmitterSample PointEmitter::sample(EmitterQuery& q, const Point2f&) const {
    const Vector3f to_light = position_ - q.ref;
    const float d2 = to_light.squaredNorm();
    if (!(d2 > 0.0f)) return {};
    q.distance = std::sqrt(d2);
    q.wi = to_light / q.distance;
    q.p = position_;
    q.n = -q.wi;
    return {intensity_ / d2, 1.0f};
}

std::string PointEmitter::to_string() const {
    return fmt::format("PointEmitter[position ({}, {}, {}), intensity ({}, {}, {})]", position_.x(), position_.y(),
                       position_.z(), intensity_.x(), intensity_.y(), intensity_.z());
}

}  // namespace wb
