// Linear RGB colour (component-wise arithmetic).
#pragma once

#include "renderer/core/math.h"

namespace wb {

using Color3f = Eigen::Array3f;

// Rec. 709 luminance, the weights used by Nori and Mitsuba.
inline float luminance(const Color3f& c) {
    return 0.212671f * c.x() + 0.715160f * c.y() + 0.072169f * c.z();
}

inline bool is_finite(const Color3f& c) { return c.allFinite(); }

}  // namespace wb
