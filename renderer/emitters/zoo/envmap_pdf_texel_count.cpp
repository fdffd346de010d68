// An environment map whose density divides each cell's weight by the number
// of cells instead of by the sum of the weights: the cell's probability
// w / N, density w / N * N = w on the unit square, which integrates to the
// mean weight rather than 1.
#include "renderer/emitters/envmap.h"
#include "renderer/emitters/zoo/zoo.h"

namespace wb::emitter_zoo {
namespace {

class EnvmapPdfTexelCount final : public EnvmapEmitter {
public:
    explicit EnvmapPdfTexelCount(const EnvmapTexels& texels) : EnvmapEmitter(texels, 1.0f, Transform(), 1.0f) {}

protected:
    // BUG: the weight itself, i.e. normalised by the cell count, not the weight sum.
    void cell_densities(size_t n, const Point2f* s, float* out) const override {
        const warp::PiecewiseConstant2D& d = distribution();
        for (size_t i = 0; i < n; ++i) {
            const bool inside = s[i].x() >= 0 && s[i].x() <= 1 && s[i].y() >= 0 && s[i].y() <= 1;
            out[i] = inside ? d.weight(d.column_of(s[i].x()), d.row_of(s[i].y())) : 0.0f;
        }
    }

    std::string to_string() const override { return "zoo/envmap_pdf_texel_count"; }
};

}  // namespace

Entry envmap_pdf_texel_count() {
    return environment_entry<EnvmapPdfTexelCount>(
        "envmap_pdf_texel_count", "pdf() normalises a cell's weight by the number of cells instead of the sum of the weights");
}

}  // namespace wb::emitter_zoo
