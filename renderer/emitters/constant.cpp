#include "renderer/emitters/constant.h"

#include "renderer/warps/warps.h"

namespace wb {

ConstantEmitter::ConstantEmitter(const Color3f& radiance, float scene_radius)
    : radiance_(radiance), scene_radius_(scene_radius) {}

EmitterSample ConstantEmitter::sample(EmitterQuery& q, const Point2f& u) const {
    q.wi = warp::square_to_uniform_sphere(u);
    q.distance = Infinity;
    return {radiance_ * (4.0f * Pi), Inv4Pi};
}

// What crosses a disk of the scene's radius from all directions: the power
// an environment can deliver to the scene (pbrt-v3, sec. 12.6).
float ConstantEmitter::power() const { return 4.0f * Pi * Pi * sqr(scene_radius_) * luminance(radiance_); }

std::string ConstantEmitter::to_string() const {
    return fmt::format("ConstantEmitter[radiance ({}, {}, {})]", radiance_.x(), radiance_.y(), radiance_.z());
}

}  // namespace wb
