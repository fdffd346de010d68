#include "renderer/warps/warps.h"
#include "renderer/warps/zoo/warp_zoo.h"

namespace wb::warp::zoo {

// BUG: r = u crowds samples towards the centre (density 1 / (2 pi r)).
Point2f uniform_disk_linear_radius(const Point2f& u) {
    const float phi = 2.0f * Pi * u.y();
    return {u.x() * std::cos(phi), u.x() * std::sin(phi)};
}

float uniform_disk_linear_radius_pdf(const Point2f& p) { return square_to_uniform_disk_pdf(p); }

}  // namespace wb::warp::zoo
