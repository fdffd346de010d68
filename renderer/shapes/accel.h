// Ray queries on Embree 3: one device and one scene holding every shape;
// a hit's geometry id is the shape's index.
#pragma once

#include "renderer/shapes/shape.h"

#include <vector>

namespace wb {

class Accel {
public:
    explicit Accel(std::vector<const Shape*> shapes);
    ~Accel();
    Accel(const Accel&) = delete;
    Accel& operator=(const Accel&) = delete;

    // Nearest hit with t in (ray.tmin, ray.tmax).
    bool intersect(const Ray3f& ray, Intersection& its) const;
    // The same for n rays at once (Embree's ray streams, packets of rays
    // traversed together: the checks' shadow rays of a batch of light
    // samples, which share their origin); its[i].shape is null where ray i
    // hit nothing. What intersect() finds, but for rays along an edge shared
    // by two triangles, where the packet kernel may decide the tie otherwise.
    void intersect_n(size_t n, const Ray3f* rays, Intersection* its) const;
    // Any hit with t in (ray.tmin, ray.tmax).
    bool occluded(const Ray3f& ray) const;
    // Distance to the nearest hit (Infinity for none): the traversal alone,
    // without the surface interaction, for `warpbench bench`'s ceiling.
    float nearest_distance(const Ray3f& ray) const;

private:
    RTCRayHit nearest_hit(const Ray3f& ray) const;

    std::vector<const Shape*> shapes_;
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
};

}  // namespace wb
