// A chart of the directions from a point that meet a plane: each direction
// is binned by where it meets the plane. Light on a flat emitter seen at a
// grazing angle is a sliver a few cells thin in any chart centred on the
// direction toward it, and the cubature does not resolve its outline; in
// the plane of the light its outline is where the light's own edges are, and
// the chart can put them on cell boundaries (see make_plane_domain).
#pragma once

#include "validation/stats/domain.h"

#include <memory>

namespace wb::stats {

// How the plane is cut into the parameter square, about `origin`:
//  Cartesian: (a, b) = w tan(pi (p - 1/2)) along (e1, e2), so the lines
//             a = +-w, b = +-w are the parameter lines 1/4 and 3/4 (cell
//             boundaries of any grid whose sizes are multiples of 4);
//  Polar:     (phi / 2 pi, rho^2 / (rho^2 + w^2)) about origin, so the
//             circle rho = w is the parameter line y = 1/2.
enum class PlaneChart { Cartesian, Polar };

// The hemisphere of directions from `eye` toward the plane through `origin`
// spanned by the orthonormal (e1, e2) (eye must not be on the plane);
// directions away from it are outside the domain. Jacobian: d omega / dA =
// |h| / r^3 (h the eye's height over the plane, r its distance to the point
// met; Veach 1997, eq. 8.10 with cos = |h| / r) times dA / dp of the chart.
std::unique_ptr<Domain> make_plane_domain(const Vec3& eye, const Vec3& origin, const Vec3& e1, const Vec3& e2,
                                          double width, PlaneChart chart);

}  // namespace wb::stats
