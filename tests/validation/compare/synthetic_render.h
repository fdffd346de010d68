// Small synthetic renders for comparison tests: a smooth image times
// per-sample noise, rendered by the real progressive renderer so that the
// variance channels are the ones renders carry.
#pragma once

#include "renderer/render/filter.h"
#include "renderer/render/render.h"

#include <cmath>

namespace wb::testing {

struct SyntheticScene {
    int size = 64;
    float noise = 1.0f;  // per-sample multiplicative noise: 1 + noise * (u - 1/2)
    float bias = 1.0f;   // multiplies every sample
};

inline Color3f smooth_pattern(const Point2f& p, int size) {
    const float s = 1.0f / float(size);
    return {0.6f + 0.4f * std::sin(6.0f * p.x() * s), 0.3f + 0.2f * p.y() * s, 0.25f};
}

inline Image render_synthetic(const SyntheticScene& scene, uint32_t spp, uint64_t seed) {
    SceneNode box;
    box.type = "box";
    const auto filter = create_filter(box);
    RenderTask task{{scene.size, scene.size}, filter.get(), [&](const Point2f& p, Sampler& sampler) -> Color3f {
                        const float u = sampler.next_1d();
                        return scene.bias * (1.0f + scene.noise * (u - 0.5f)) * smooth_pattern(p, scene.size);
                    }};
    RenderOptions options;
    options.spp = spp;
    options.seed = seed;
    return render(task, options).image;
}

}  // namespace wb::testing
