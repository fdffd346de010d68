#include "renderer/shapes/accel.h"

#include <algorithm>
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

void Accel::intersect_n(size_t n, const Ray3f* rays, Intersection* its) const {
    constexpr size_t Packet = 16;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (size_t first = 0; first < n; first += Packet) {
        const size_t count = std::min(Packet, n - first);
        alignas(64) RTCRayHit16 packet;
        alignas(64) int valid[Packet];
        for (size_t k = 0; k < Packet; ++k) {
            const Ray3f& ray = rays[first + (k < count ? k : 0)];
            valid[k] = k < count ? -1 : 0;
            packet.ray.org_x[k] = ray.o.x();
            packet.ray.org_y[k] = ray.o.y();
            packet.ray.org_z[k] = ray.o.z();
            packet.ray.dir_x[k] = ray.d.x();
            packet.ray.dir_y[k] = ray.d.y();
            packet.ray.dir_z[k] = ray.d.z();
            packet.ray.tnear[k] = ray.tmin;
            packet.ray.tfar[k] = ray.tmax;
            packet.ray.time[k] = 0.0f;
            packet.ray.mask[k] = ~0u;
            packet.ray.id[k] = 0;
            packet.ray.flags[k] = 0;
            packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene_, &context, &packet);
        for (size_t k = 0; k < count; ++k) {
            const size_t i = first + k;
            its[i] = Intersection{};
            if (packet.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID)
                shapes_[packet.hit.geomID[k]]->fill_intersection(rays[i], packet.ray.tfar[k], packet.hit.primID[k],
                                                                 Point2f(packet.hit.u[k], packet.hit.v[k]), its[i]);
        }
    }
}

bool Accel::occluded(const Ray3f& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = to_embree(ray);
    rtcOccluded1(scene_, &context, &r);
    return r.tfar == -Infinity;
}

}  // namespace wb
