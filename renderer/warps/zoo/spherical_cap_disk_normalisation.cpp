#include "renderer/warps/warps.h"
#include "renderer/warps/zoo/warp_zoo.h"

namespace wb::warp::zoo {

Vector3f spherical_cap_disk_normalisation(const Point2f& u, float cos_theta_max) {
    return square_to_uniform_spherical_cap(u, cos_theta_max);
}

// BUG: 1 / (pi sin^2) integrates to 2 / (1 + cos_theta_max) over the cap.
float spherical_cap_disk_normalisation_pdf(const Vector3f& v, float cos_theta_max) {
    if (v.z() < cos_theta_max) return 0.0f;
    return InvPi / (1.0f - cos_theta_max * cos_theta_max);
}

}  // namespace wb::warp::zoo
