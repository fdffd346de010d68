// An area light's samples (area_emission_formulas.h) on batches of floats.
#include "renderer/core/simd_target.h"
#include "renderer/emitters/area_emission_formulas.h"
#include "renderer/emitters/area_emission_kernels.h"

namespace wb::simd::WB_SIMD_ISA {

void area_emission_samples_n(size_t n, const EmitterQuery* q, const float* pdf, const Color3f& radiance, EmitterSample* out) {
    if (n == 0) return;
    const auto field = [&](const float* first) { return strided(first, sizeof(EmitterQuery)); };
    const StridedLanes<float> nx = field(&q[0].n.x()), ny = field(&q[0].n.y()), nz = field(&q[0].n.z());
    const StridedLanes<float> wx = field(&q[0].wi.x()), wy = field(&q[0].wi.y()), wz = field(&q[0].wi.z());
    const StridedLanes<float> density = strided(pdf);
    const Vec3<Floats> light{Floats(radiance.x()), Floats(radiance.y()), Floats(radiance.z())};
    for_each_group(n, Floats::size, [&](size_t first, size_t count) {
        const auto s = area_emission::sampled(Vec3<Floats>{nx(first, count), ny(first, count), nz(first, count)},
                                              Vec3<Floats>{wx(first, count), wy(first, count), wz(first, count)},
                                              density(first, count), light);
        scatter(s.weight.x, first, count, [&](size_t i, float v) { out[i].weight.x() = v; });
        scatter(s.weight.y, first, count, [&](size_t i, float v) { out[i].weight.y() = v; });
        scatter(s.weight.z, first, count, [&](size_t i, float v) { out[i].weight.z() = v; });
        scatter(s.pdf, first, count, [&](size_t i, float v) { out[i].pdf = v; });
    });
}

}  // namespace wb::simd::WB_SIMD_ISA
