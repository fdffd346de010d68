// The one in-memory scene model both dialects load into.
#pragma once

#include "renderer/bsdfs/bsdf.h"
#include "renderer/core/bbox.h"
#include "renderer/core/frame.h"
#include "renderer/integrators/integrator.h"
#include "renderer/render/camera.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace wb {

class Shape;
class Emitter;

struct Intersection {
    float t = Infinity;
    Point3f p{0, 0, 0};
    Point2f uv{0, 0};
    Frame shading;   // shading frame (interpolated normal when present)
    Frame geometric; // geometric frame (true face normal)
    const Shape* shape = nullptr;

    Vector3f to_local(const Vector3f& d) const { return shading.to_local(d); }
    Vector3f to_world(const Vector3f& d) const { return shading.to_world(d); }
};

// Render settings read from the scene file (sampler and film).
struct RenderSettings {
    uint32_t spp = 16;
    uint64_t seed = 0;
};

class Scene {
public:
    Scene();
    ~Scene();

    bool intersect(const Ray3f& ray, Intersection& its) const;
    bool occluded(const Ray3f& ray) const;

    const Camera& camera() const { return *camera_; }
    const Integrator& integrator() const { return *integrator_; }
    void set_integrator(std::unique_ptr<Integrator> integrator);
    const RenderSettings& settings() const { return settings_; }
    RenderSettings& settings() { return settings_; }
    const std::vector<std::unique_ptr<Shape>>& shapes() const { return shapes_; }
    const BoundingBox3f& bbox() const { return bbox_; }
    const std::string& source_file() const { return source_file_; }

    // Builds the scene from its parsed node tree.
    static std::unique_ptr<Scene> build(const SceneNode& root);

private:
    struct Accel;
    std::unique_ptr<Accel> accel_;
    std::unique_ptr<Camera> camera_;
    std::unique_ptr<Integrator> integrator_;
    std::vector<std::unique_ptr<Shape>> shapes_;
    std::vector<std::unique_ptr<BSDF>> bsdfs_;
    RenderSettings settings_;
    BoundingBox3f bbox_;
    std::string source_file_;
};

// `-D name=value` overrides of Mitsuba <default> values.
using SceneDefines = std::map<std::string, std::string>;

// Parses a scene (or Nori test) file of either dialect into its node tree.
// The dialect is detected from the root element.
std::shared_ptr<SceneNode> parse_scene_file(const std::string& path, const SceneDefines& defines = {});
// parse_scene_file + Scene::build.
std::unique_ptr<Scene> load_scene(const std::string& path, const SceneDefines& defines = {});

}  // namespace wb
