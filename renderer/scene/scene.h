// The one in-memory scene model both dialects load into.
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/core/bbox.h"
#include "renderer/emitters/emitter.h"
#include "renderer/integrators/integrator.h"
#include "renderer/render/camera.h"
#include "renderer/shapes/intersection.h"

#include <tbb/enumerable_thread_specific.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace wb {

class Accel;
class Shape;

// The rays a render traced, thread after thread, each kind in the order
// its thread traced them.
struct RayLog {
    std::vector<Ray3f> nearest;  // intersect()
    std::vector<Ray3f> shadow;   // occluded()
    size_t size() const { return nearest.size() + shadow.size(); }
};

// Render settings read from the scene file (the sensor's sampler).
struct RenderSettings {
    uint32_t spp = 4;  // Mitsuba's independent sampler default
    uint64_t seed = 0;
};

class Scene {
public:
    Scene();
    ~Scene();

    // Nearest hit with t in (ray.tmin, ray.tmax).
    bool intersect(const Ray3f& ray, Intersection& its) const;
    // Whether anything lies on the ray with t in (ray.tmin, ray.tmax).
    bool occluded(const Ray3f& ray) const;
    // Rays traced by intersect() and occluded() since the last reset, over
    // all threads (for rays-per-second figures).
    uint64_t rays_traced() const;
    void reset_ray_count();
    // While logging, intersect() and occluded() also keep every ray they are
    // given (per thread), so that `warpbench bench render` can trace a
    // render's own rays again without the rest of the render.
    void start_ray_log();
    // Stops logging and returns the rays, thread by thread, then cleared.
    RayLog take_ray_log();
    // The ray-query structure itself: queries through it are not counted.
    const Accel& accel() const { return *accel_; }

    const Camera& camera() const { return *camera_; }
    const Integrator& integrator() const { return *integrator_; }
    // Replaces the integrator (e.g. --integrator) and preprocesses it.
    void set_integrator(std::unique_ptr<Integrator> integrator);
    const RenderSettings& settings() const { return settings_; }
    RenderSettings& settings() { return settings_; }
    const std::vector<std::unique_ptr<Shape>>& shapes() const { return shapes_; }
    // Every emitter declared in the file, in file order: area emitters (also
    // reachable through Shape::area_emitter) and top-level ones. They are
    // parsed and validated but not built yet.
    const std::vector<std::shared_ptr<const SceneNode>>& emitter_nodes() const { return emitter_nodes_; }
    // The emitters built from emitter_nodes(): area lights first (in shape
    // order), then the top-level ones; emitters()[i]->index() == i.
    const std::vector<std::unique_ptr<Emitter>>& emitters() const { return emitters_; }
    const BoundingBox3f& bbox() const { return bbox_; }
    const std::string& source_file() const { return source_file_; }

    // Builds the scene from its parsed node tree. A non-empty
    // `integrator_override` replaces the file's integrator (which is then
    // not built at all, so a file naming an integrator that does not exist
    // yet still renders with --integrator).
    static std::unique_ptr<Scene> build(const SceneNode& root, const std::string& integrator_override = "");

private:
    friend class SceneBuilder;
    std::unique_ptr<Accel> accel_;
    // Per-thread counts behind a native TLS key: the default hashed lookup
    // by thread id cost 4 % of a cbox render (two lookups per path vertex).
    mutable tbb::enumerable_thread_specific<uint64_t, tbb::cache_aligned_allocator<uint64_t>, tbb::ets_key_per_instance>
        rays_{0};
    bool logging_rays_ = false;
    mutable tbb::enumerable_thread_specific<RayLog> ray_logs_;
    std::unique_ptr<Camera> camera_;
    std::unique_ptr<Integrator> integrator_;
    std::vector<std::unique_ptr<Shape>> shapes_;
    std::vector<std::unique_ptr<BSDF>> bsdfs_;
    std::vector<std::shared_ptr<const SceneNode>> emitter_nodes_;
    std::vector<std::unique_ptr<Emitter>> emitters_;
    RenderSettings settings_;
    BoundingBox3f bbox_;
    std::string source_file_;
};

// `-D name=value` overrides of Mitsuba <default> values.
using SceneDefines = std::map<std::string, std::string>;

// Parses a scene (or Nori test) file of either dialect into its node tree.
// The dialect is detected from the root element.
std::shared_ptr<SceneNode> parse_scene_file(const std::string& path, const SceneDefines& defines = {});
// The same for scene text held in memory, parsed as if read from
// `virtual_path` (used in error messages and to resolve relative paths).
std::shared_ptr<SceneNode> parse_scene_string(const std::string& text, const std::string& virtual_path,
                                              const SceneDefines& defines = {});
// parse_scene_file + Scene::build.
std::unique_ptr<Scene> load_scene(const std::string& path, const SceneDefines& defines = {},
                                  const std::string& integrator_override = "");

}  // namespace wb
