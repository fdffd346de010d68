// render() for a loaded scene: its camera, filter and integrator.
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"

namespace wb {

RenderResult render(const Scene& scene, const RenderOptions& options) {
    const Camera& camera = scene.camera();
    const Integrator& integrator = scene.integrator();
    RenderTask task{camera.resolution(), &camera.filter(), [&](const Point2f& film, Sampler& sampler) {
                        return integrator.Li(scene, sampler, camera.generate_ray(film));
                    }};
    return render(task, options);
}

}  // namespace wb
