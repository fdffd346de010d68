// An area light whose pdf() forgets to convert the area density to solid
// angle (Veach 1997, eq. 8.10: p_omega = p_A d^2 / |cos theta_light|).
#include "renderer/emitters/area.h"
#include "renderer/emitters/zoo/zoo.h"
#include "renderer/shapes/shape.h"

namespace wb::emitter_zoo {
namespace {

class AreaPdfAreaMeasure : public AreaEmitter {
public:
    using AreaEmitter::AreaEmitter;

    float pdf(const EmitterQuery& q) const override {
        // BUG: 1 / area, the density per unit area, without d^2 / |cos|.
        return AreaEmitter::pdf(q) > 0.0f ? shape().pdf_position() : 0.0f;
    }
    std::string to_string() const override { return "zoo/area_pdf_area_measure"; }
};

}  // namespace

Entry area_pdf_area_measure() {
    return {"area_pdf_area_measure", "rectangle",
            "pdf() returns the area density 1/A, not converted to solid angle (no distance^2 / cos)", "emitter_chi2",
            &correct_mesh,
            [](const Shape& shape, const Color3f& radiance) -> std::unique_ptr<Emitter> {
                return std::make_unique<AreaPdfAreaMeasure>(shape, radiance);
            }};
}

}  // namespace wb::emitter_zoo
