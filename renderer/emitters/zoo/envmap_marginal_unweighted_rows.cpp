// An environment map whose marginal over rows is built from the rows'
// luminance sums without the sin theta weight, while pdf() gives each cell
// its sin-theta-weighted share: rows near the poles are sampled as often as
// the equator's although the density says they carry less.
#include "renderer/emitters/envmap.h"
#include "renderer/emitters/zoo/zoo.h"

namespace wb::emitter_zoo {
namespace {

class EnvmapMarginalUnweightedRows final : public EnvmapEmitter {
public:
    explicit EnvmapMarginalUnweightedRows(const EnvmapTexels& texels) : EnvmapEmitter(texels, 1.0f, Transform(), 1.0f),
          unweighted_(cell_weights(texels, false), texels.width, texels.height - 1) {}

protected:
    // BUG: samples the distribution of the unweighted luminance.
    void sample_cell_points(size_t n, const Point2f* u, Point2f* s) const override { unweighted_.sample_n(n, u, s, nullptr); }

    std::string to_string() const override { return "zoo/envmap_marginal_unweighted_rows"; }

private:
    warp::PiecewiseConstant2D unweighted_;
};

}  // namespace

Entry envmap_marginal_unweighted_rows() {
    return environment_entry<EnvmapMarginalUnweightedRows>(
        "envmap_marginal_unweighted_rows", "the marginal over rows is built from unweighted luminance sums (no sin theta) while pdf() weights by sin theta");
}

}  // namespace wb::emitter_zoo
