// Emitters: where light comes from. Every query is made from a reference
// point `ref` that receives light; directions point from ref toward the
// emitter, densities are per unit solid angle at ref (Veach 1997, sec. 8.1:
// converting area densities to solid angle is the emitter's business, so
// that integrators can compare them with BSDF densities for MIS).
#pragma once

#include "renderer/core/color.h"
#include "renderer/core/math.h"

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace wb {

struct Intersection;

// A direction from `ref` toward an emitter and where it lands.
struct EmitterQuery {
    Point3f ref{0, 0, 0};  // the point receiving light
    Vector3f wi{0, 0, 1};  // unit direction from ref toward the emitter
    Point3f p{0, 0, 0};    // the point on the emitter (environments: none)
    Normal3f n{0, 0, 1};   // the emitter's surface normal at p
    float distance = Infinity;

    EmitterQuery() = default;
    explicit EmitterQuery(const Point3f& ref_) : ref(ref_) {}
    // The emitter surface a ray from `ref` along `wi` found at `its`.
    EmitterQuery(const Point3f& ref_, const Vector3f& wi_, const Intersection& its);
    // A ray from `ref` along `wi` that left the scene (environment lookups).
    static EmitterQuery escaped(const Point3f& ref, const Vector3f& wi);
};

struct EmitterSample {
    // Radiance arriving at ref along -wi divided by the density of wi
    // (delta emitters: the arriving radiance weight, intensity / distance^2).
    Color3f weight = Color3f::Zero();
    // Solid-angle density of wi; 1 for delta emitters (a discrete choice).
    float pdf = 0.0f;
};

class Emitter {
public:
    virtual ~Emitter() = default;

    // Radiance that arrives at q.ref along -q.wi from q.p (zero for delta
    // emitters, which no ray can hit).
    virtual Color3f eval(const EmitterQuery& q) const = 0;
    // Chooses q.wi toward the emitter for q.ref (filling p, n, distance).
    virtual EmitterSample sample(EmitterQuery& q, const Point2f& u) const = 0;
    // The solid-angle density with which sample() would produce q.wi.
    virtual float pdf(const EmitterQuery& q) const = 0;
    // The same for n queries at once (the checks' million-sample tests):
    // one sample() or pdf() per query, unless the emitter has batched forms.
    virtual void sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const;
    virtual void pdf_n(size_t n, const EmitterQuery* q, float* out) const;

    // Point lights: sampled but never hit.
    virtual bool is_delta() const { return false; }
    // Infinitely far away: found by rays that leave the scene.
    virtual bool is_environment() const { return false; }
    // Total emitted power (luminance, watts up to a constant), for choosing
    // emitters in proportion to it.
    virtual float power() const = 0;
    virtual std::string to_string() const = 0;

    // Position in the scene's emitter list (light choice tables use it).
    uint32_t index() const { return index_; }
    void set_index(uint32_t index) { index_ = index; }

private:
    uint32_t index_ = 0;
};

}  // namespace wb
