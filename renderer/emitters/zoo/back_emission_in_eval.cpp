// A one-sided area light whose eval() also emits from its back, while
// sample() (through AreaEmitter::emitted) stays one-sided: light sampling
// and BSDF sampling then see different lights.
#include "renderer/emitters/area.h"
#include "renderer/emitters/zoo/zoo.h"

namespace wb::emitter_zoo {
namespace {

class BackEmissionInEval : public AreaEmitter {
public:
    using AreaEmitter::AreaEmitter;

    Color3f eval(const EmitterQuery&) const override {
        // BUG: no test of the side (q.n . q.wi < 0): both sides emit.
        return radiance();
    }
    std::string to_string() const override { return "zoo/back_emission_in_eval"; }
};

}  // namespace

Entry back_emission_in_eval() {
    return {"back_emission_in_eval", "rectangle",
            "eval() emits from the back of a one-sided light too, sample() only from its front",
            "emitter_consistency", &correct_mesh,
            [](const Shape& shape, const Color3f& radiance) -> std::unique_ptr<Emitter> {
                return std::make_unique<BackEmissionInEval>(shape, radiance);
            }};
}

}  // namespace wb::emitter_zoo
