// An area light's sample (renderer/emitters/area.h), written once over the
// lane type F (renderer/core/simd.h): area.cpp calls it with F = float,
// area_emission_kernels.cpp with the batch of each instruction set.
#pragma once

#include "renderer/core/simd.h"

#include <limits>

namespace wb::area_emission {

using simd::Vec3;

template <class F>
struct Sampled {
    Vec3<F> weight;
    F pdf;
};

// The radiance leaving the light's point of normal n toward ref along -wi
// (wi from ref toward the light): the light emits from its front side only,
// so radiance reaches ref where n . wi < 0.
template <class F>
Vec3<F> emitted(const Vec3<F>& n, const Vec3<F>& wi, const Vec3<F>& radiance) {
    const auto front = simd::dot(n, wi) < F(0.0f);
    const F zero(0.0f);
    return {simd::select(front, radiance.x, zero), simd::select(front, radiance.y, zero),
            simd::select(front, radiance.z, zero)};
}

// The sample of that direction drawn with solid-angle density pdf: the
// radiance arriving over pdf; no sample (weight 0, pdf 0) where pdf is not
// positive and finite. Every lane of the selects is computed: a batch's
// samples face ref or not at random (half of a cube's).
template <class F>
Sampled<F> sampled(const Vec3<F>& n, const Vec3<F>& wi, const F& pdf, const Vec3<F>& radiance) {
    const auto valid = pdf > F(0.0f) && pdf < F(std::numeric_limits<float>::infinity());
    const Vec3<F> arriving = emitted(n, wi, radiance);
    const F density = simd::select(valid, pdf, F(1.0f)), zero(0.0f);
    return {{simd::select(valid, arriving.x / density, zero), simd::select(valid, arriving.y / density, zero),
             simd::select(valid, arriving.z / density, zero)},
            simd::select(valid, pdf, zero)};
}

}  // namespace wb::area_emission
