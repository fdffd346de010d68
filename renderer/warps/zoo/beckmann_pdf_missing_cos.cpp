#include "renderer/warps/microfacet.h"
#include "renderer/warps/zoo/warp_zoo.h"

namespace wb::warp::zoo {

Vector3f beckmann_pdf_missing_cos(const Point2f& u, float alpha) {
    return MicrofacetDistribution(MicrofacetType::Beckmann, alpha).sample(u);
}

// BUG: D(m) instead of D(m) cos(theta_m).
float beckmann_pdf_missing_cos_pdf(const Vector3f& m, float alpha) {
    return MicrofacetDistribution(MicrofacetType::Beckmann, alpha).D(m);
}

}  // namespace wb::warp::zoo
