// Constructors of the individual reconstruction filters, used by
// create_filter (filter.cpp). Each reads its parameters in canonical names
// and rejects values that make no sense.
#pragma once

#include "renderer/render/filter.h"

namespace wb {

std::unique_ptr<ReconstructionFilter> make_box_filter(const Properties& props);
std::unique_ptr<ReconstructionFilter> make_tent_filter(const Properties& props);
std::unique_ptr<ReconstructionFilter> make_gaussian_filter(const Properties& props);
std::unique_ptr<ReconstructionFilter> make_mitchell_filter(const Properties& props);

// A filter radius: positive, finite and at most a few pixels (larger would
// make every sample touch hundreds of pixels, which is never meant).
inline float read_filter_radius(const Properties& props, float def) {
    return props.get_float_in("radius", def, 1e-3f, 16.0f);
}

}  // namespace wb
