// The warp bug zoo: deliberately wrong warps, each a correct sampler paired
// with one classic mistake, so the validation suite can show it catches
// them. Same signatures as the correct warps in warps.h.
#pragma once

#include "renderer/core/math.h"

#include <string>
#include <vector>

namespace wb::warp::zoo {

// Cosine-weighted samples, uniform-hemisphere pdf 1/(2 pi).
Vector3f cosine_hemisphere_uniform_pdf(const Point2f& u);
float cosine_hemisphere_uniform_pdf_pdf(const Vector3f& v);

// Beckmann normals with pdf D(m): the cos(theta_m) of Nori's convention is missing.
Vector3f beckmann_pdf_missing_cos(const Point2f& u, float alpha);
float beckmann_pdf_missing_cos_pdf(const Vector3f& m, float alpha);

// Disk with radius r = u instead of sqrt(u), still claiming density 1/pi.
Point2f uniform_disk_linear_radius(const Point2f& u);
float uniform_disk_linear_radius_pdf(const Point2f& p);

// Uniform cap samples normalised by the flat disk area pi sin^2(theta_max)
// instead of the cap's solid angle 2 pi (1 - cos(theta_max)).
Vector3f spherical_cap_disk_normalisation(const Point2f& u, float cos_theta_max);
float spherical_cap_disk_normalisation_pdf(const Vector3f& v, float cos_theta_max);

struct WarpZooEntry {
    std::string name;       // the function name above
    std::string imitates;   // the correct warp, as named in warps.h
    std::string bug;        // one line
    std::string caught_by;  // "chi2"
};

const std::vector<WarpZooEntry>& warp_zoo_catalog();

}  // namespace wb::warp::zoo
