#include "renderer/warps/warps.h"
#include "renderer/warps/zoo/warp_zoo.h"

namespace wb::warp::zoo {

Vector3f cosine_hemisphere_uniform_pdf(const Point2f& u) { return square_to_cosine_hemisphere(u); }

// BUG: the uniform-hemisphere density, not cos(theta) / pi.
float cosine_hemisphere_uniform_pdf_pdf(const Vector3f& v) { return square_to_uniform_hemisphere_pdf(v); }

}  // namespace wb::warp::zoo
