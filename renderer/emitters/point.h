// Point light with uniform intensity (W/sr) in all directions.
#pragma once

#include "renderer/emitters/emitter.h"

namespace wb {

class PointEmitter final : public Emitter {
public:
    PointEmitter(const Point3f& position, const Color3f& intensity);

    Color3f eval(const EmitterQuery&) const override { return Color3f::Zero(); }
    EmitterSample sample(EmitterQuery& q, const Point2f& u) const override;
    float pdf(const EmitterQuery&) const override { return 0.0f; }
    bool is_delta() const override { return true; }
    float power() const override { return 4.0f * Pi * luminance(intensity_); }
    std::string to_string() const override;

private:
    Point3f position_;
    Color3f intensity_;
};

}  // namespace wb
