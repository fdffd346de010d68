#include "renderer/shapes/accel.h"

#include <stdexcept>

namespace wb {
namespace {

RTCRay to_embree(const Ray3f& ray) {
    RTCRay r;
    r.org_x = ray.o.x();
    r.org_y = ray.o.y();
    r.org_z = ray.o.z();
    r.dir_x = ray.d.x();
    r.dir_y = ray.d.y();
    r.dir_z = ray.d.z();
    r.tnear = ray.tmin;
    r.tfar = ray.tmax;
    r.time = 0.0f;
    r.mask = ~0u;
    r.id = 0;
    r.flags = 0;
    return r;
}

void check_device(RTCDevice device, const char* when) {
    const RTCError error = rtcGetDeviceError(device);
    if (error != RTC_ERROR_NONE) throw std::runtime_error(fmt::format("Embree error {} while {}", static_cast<int>(error), when));
}

}  // namespace

Accel::Accel(std::vector<const Shape*> shapes) : shapes_(std::move(shapes)) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("cannot create an Embree device");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    // Renders trace millions of rays through a scene built once: a slower,
    // better hierarchy pays for itself.
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
        RTCGeometry geometry = shapes_[i]->create_embree_geometry(device_);
        rtcAttachGeometryByID(scene_, geometry, static_cast<unsigned>(i));
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(scene_);
    check_device(device_, "building the acceleration structure");
}

Accel::~Accel() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
}

RTCRayHit Accel::nearest_hit(const Ray3f& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayhit;
    rayhit.ray = to_embree(ray);
    rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rayhit);
    return rayhit;
}

float Accel::nearest_distance(const Ray3f& ray) const {
    const RTCRayHit rayhit = nearest_hit(ray);
    return rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID ? Infinity : rayhit.ray.tfar;
}

bool Accel::intersect(const Ray3f& ray, Intersection& its) const {
    const RTCRayHit rayhit = nearest_hit(ray);
    if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    shapes_[rayhit.hit.geomID]->fill_intersection(ray, rayhit.ray.tfar, rayhit.hit.primID,
                                                  Point2f(rayhit.hit.u, rayhit.hit.v), its);
    return true;
}

bool Accel::occluded(const Ray3f& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = to_embree(ray);
    rtcOccluded1(scene_, &context, &r);
    return r.tfar == -Infinity;
}

}  // namespace wb
