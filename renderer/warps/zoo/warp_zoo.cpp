#include "renderer/warps/zoo/warp_zoo.h"

namespace wb::warp::zoo {

const std::vector<WarpZooEntry>& warp_zoo_catalog() {
    static const std::vector<WarpZooEntry> catalog = {
        {"cosine_hemisphere_uniform_pdf", "square_to_cosine_hemisphere",
         "cosine-weighted hemisphere samples with the uniform-hemisphere pdf", "chi2"},
        {"beckmann_pdf_missing_cos", "square_to_beckmann", "Beckmann pdf D(m) missing the cos(theta_m) factor",
         "chi2"},
        {"uniform_disk_linear_radius", "square_to_uniform_disk", "uniform disk with r = u instead of sqrt(u)",
         "chi2"},
        {"spherical_cap_disk_normalisation", "square_to_uniform_spherical_cap",
         "spherical cap pdf normalised by pi sin^2(theta_max) instead of 2 pi (1 - cos(theta_max))", "chi2"},
    };
    return catalog;
}

}  // namespace wb::warp::zoo
