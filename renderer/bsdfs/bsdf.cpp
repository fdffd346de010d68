#include "renderer/bsdfs/bsdf.h"

namespace wb {

const char* to_string(Lobe lobe) {
    switch (lobe) {
        case Lobe::None: return "none";
        case Lobe::DiffuseReflection: return "diffuse reflection";
        case Lobe::GlossyReflection: return "glossy reflection";
        case Lobe::GlossyTransmission: return "glossy transmission";
        case Lobe::SpecularReflection: return "specular reflection";
        case Lobe::SpecularTransmission: return "specular transmission";
    }
    return "?";
}

}  // namespace wb
