#include "validation/checks/emitter_checks.h"

#include "renderer/core/log.h"
#include "renderer/emitters/constant.h"
#include "renderer/emitters/point.h"
#include "renderer/emitters/zoo/zoo.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"
#include "renderer/warps/warps.h"
#include "validation/checks/lobe_domain.h"

#include <fmt/format.h>

namespace wb::checks {
namespace {

using stats::Vec3;

const Color3f Radiance(1.0f, 2.0f, 4.0f);
// Rows of the chi2 grid (twice as many columns).
constexpr int Resolution = 20;

// Directions from the light toward the reference points (no symmetry axis
// of the shapes: a mistake that cancels along an axis still shows).
Vector3f toward(float x, float y, float z) { return Vector3f(x, y, z).normalized(); }

// The pyramid over [-0.5, 0.5]^2 with its apex off centre: four triangles
// whose areas differ by a factor of about 3, all facing +z.
MeshData make_pyramid() {
    MeshData m;
    m.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}, {0.25f, 0.15f, 0.2f}};
    m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    return m;
}

// The shape's own (possibly buggy) mesh, scaled to [-0.5, 0.5] in x and y.
std::unique_ptr<TriangleMesh> make_mesh(const std::string& kind, const emitter_zoo::Entry* bug) {
    MeshOptions options;
    MeshData data;
    if (kind == "rectangle") {
        data = make_rectangle();
        options.to_world = Transform::scale(Vector3f(0.5f, 0.5f, 1.0f));
    } else if (kind == "cube") {
        data = make_cube();
        options.to_world = Transform::scale(Vector3f::Constant(0.5f));
    } else {
        data = make_pyramid();
    }
    return bug ? bug->make_shape(std::move(data), options) : emitter_zoo::correct_mesh(std::move(data), options);
}

// A sample's point hidden by another part of the light (a cube's far faces
// behind its near ones): the integrators' shadow ray would discard it.
bool hidden(const EmitterSetup& setup, const EmitterQuery& q) {
    if (!setup.accel || !std::isfinite(q.distance)) return false;
    return setup.accel->occluded(Ray3f(q.ref, q.wi, 0.0f, q.distance * (1.0f - 1e-4f)));
}

// What a ray from ref along wi finds on the light, as the integrators build
// it (DirectLighting::on_surface, in_environment); nothing on a miss.
std::optional<EmitterQuery> found_query(const EmitterSetup& setup, const Point3f& ref, const Vector3f& wi) {
    if (setup.emitter->is_environment()) return EmitterQuery::escaped(ref, wi);
    if (!setup.accel) return std::nullopt;
    Intersection its;
    if (!setup.accel->intersect(Ray3f(ref, wi, 0.0f, Infinity), its)) return std::nullopt;
    return EmitterQuery(ref, wi, its);
}

double solid_angle_pdf(const EmitterSetup& setup, const Point3f& ref, const Vector3f& wi) {
    const auto q = found_query(setup, ref, wi);
    return q ? double(setup.emitter->pdf(*q)) : 0.0;
}

double light_relative_difference(double a, double b) {
    const double scale = std::max({std::abs(a), std::abs(b), 1e-30});
    return std::abs(a - b) / scale;
}

std::string light_color(const Color3f& c) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", c.x(), c.y(), c.z()); }

}  // namespace

const std::vector<std::string>& emitter_kinds() {
    static const std::vector<std::string> kinds = {"sphere", "rectangle", "mesh", "cube", "point", "constant"};
    return kinds;
}

std::shared_ptr<const EmitterSetup> make_emitter_setup(const std::string& kind, const std::string& zoo) {
    auto s = std::make_shared<EmitterSetup>();
    s->kind = kind;
    s->zoo = zoo;
    const emitter_zoo::Entry* bug = nullptr;
    std::vector<emitter_zoo::Entry> entries;
    if (!zoo.empty()) {
        entries = emitter_zoo::catalog();
        for (const auto& e : entries)
            if (e.name == zoo) bug = &e;
        if (!bug) throw InputError(fmt::format("no emitter zoo entry '{}'", zoo));
        if (bug->shape != kind) throw InputError(fmt::format("emitter zoo entry '{}' is a {} light, not a {}", zoo, bug->shape, kind));
    }
    const Vector3f out = toward(0.3f, 0.5f, 0.8f);
    if (kind == "sphere") {
        s->shape = std::make_unique<Sphere>(Point3f(0, 0, 0), 0.5f, false);
        // Far: the light is 1.4 degrees wide; close: one radius off the
        // surface; inside: area sampling of the whole sphere.
        s->references = {{"far", 20.0f * out}, {"close", 1.0f * out}, {"inside", {0.1f, 0.2f, -0.15f}}};
    } else if (kind == "rectangle" || kind == "mesh") {
        s->shape = make_mesh(kind, bug);
        // No grazing point yet: seen edge-on the light is a sliver whose
        // outline the cubature does not resolve within its budget (at 2.4
        // degrees above the plane the pdf integrated to 0.9976, at 5.7
        // degrees chi2 still rejects 1 seed in 3 by integration error).
        s->references = {{"far", 20.0f * out},
                         {"close", 0.7f * toward(0.2f, -0.3f, 0.9f)},
                         {"back", {0.2f, -0.3f, -0.8f}}};
    } else if (kind == "cube") {
        s->shape = make_mesh(kind, bug);
        s->references = {{"far", 20.0f * out}, {"close", 1.0f * out}, {"inside", {0.1f, 0.2f, -0.15f}}};
    } else if (kind == "point") {
        s->centre = Point3f(0.1f, 0.2f, 0.3f);
        s->emitter = std::make_unique<PointEmitter>(s->centre, Radiance);
        s->references = {{"far", s->centre + 20.0f * out}, {"close", s->centre + 0.5f * out}};
    } else if (kind == "constant") {
        s->emitter = std::make_unique<ConstantEmitter>(Radiance, 1.0f);
        s->references = {{"origin", {0, 0, 0}}};
    } else {
        throw InputError(fmt::format("unknown emitter kind '{}': expected sphere, rectangle, mesh, cube, point or constant", kind));
    }
    if (s->shape) {
        if (bug && kind != "sphere") {
            s->emitter = bug->make_emitter(*s->shape, Radiance);
        } else {
            s->emitter = emitter_zoo::correct_area_emitter(*s->shape, Radiance);
        }
        s->accel = std::make_unique<Accel>(std::vector<const Shape*>{s->shape.get()});
        s->one_sided = true;
    }
    return s;
}

Chi2Case make_emitter_case(std::shared_ptr<const EmitterSetup> setup, const ReferencePoint& ref, uint64_t seed) {
    Chi2Case c;
    c.name = fmt::format("emitter {} ref={}", setup->label(), ref.name);
    const Point3f o = ref.p;
    c.sample = stats::batched([setup, o](IndependentSampler& sampler) {
        EmitterQuery q(o);
        const EmitterSample s = setup->emitter->sample(q, sampler.next_2d());
        if (!(s.pdf > 0) || hidden(*setup, q)) return stats::Sample::absorbed_sample();
        return stats::Sample{q.wi.cast<double>(), 1, false, 0};
    });
    c.pdf = stats::batched([setup, o](const Vec3& d) { return solid_angle_pdf(*setup, o, d.cast<float>().normalized()); });
    if (setup->emitter->is_environment()) {
        c.domain = stats::make_sphere_domain();
    } else {
        const Vec3 centre = (setup->centre - o).cast<double>().normalized();
        c.domain = make_cone_domain(c.sample, centre, Resolution, seed);
    }
    set_resolution(c, Resolution);
    return c;
}

CheckOutcome check_emitter_consistency(const EmitterSetup& setup, uint64_t samples, uint64_t seed) {
    CheckOutcome out;
    auto fail = [&](const ReferencePoint& r, std::string why) {
        if (out.passed) out.reason = fmt::format("ref={}: {}", r.name, why);
        out.passed = false;
    };
    const Emitter& emitter = *setup.emitter;
    double worst = 0;
    auto differ = [&](double a, double b, double tolerance) {
        const double e = light_relative_difference(a, b);
        worst = std::max(worst, e);
        return e > tolerance;
    };
    // sample() and pdf() evaluate the same formula on the same query; a
    // query rebuilt from a ray hit differs by rounding (distance, normal).
    constexpr double SameQuery = 1e-5, RebuiltQuery = 1e-3;
    double intensity = -1;  // delta lights: weight * d^2, the same from every point
    IndependentSampler sampler(1, seed);
    for (size_t r = 0; r < setup.references.size() && out.passed; ++r) {
        const ReferencePoint& ref = setup.references[r];
        sampler.start_stream(r);
        for (uint64_t i = 0; i < samples && out.passed; ++i) {
            EmitterQuery q(ref.p);
            const EmitterSample s = emitter.sample(q, sampler.next_2d());
            out.samples++;
            if (!s.weight.allFinite() || (s.weight < 0).any()) {
                fail(ref, fmt::format("sample {}: weight {}", i, light_color(s.weight)));
                break;
            }
            if (!(s.pdf > 0)) {
                if (!(s.weight == 0).all()) fail(ref, fmt::format("sample {}: weight {} with pdf {}", i, light_color(s.weight), s.pdf));
                continue;
            }
            if (!(std::abs(q.wi.norm() - 1.0f) < 1e-4f)) {
                fail(ref, fmt::format("sample {}: |wi| = {}", i, q.wi.norm()));
                break;
            }
            if (emitter.is_delta()) {
                const Vector3f to_light = q.p - q.ref;
                const float d = to_light.norm();
                if (s.pdf != 1.0f) fail(ref, fmt::format("sample {}: a delta light's pdf is {}, not 1", i, s.pdf));
                else if (emitter.pdf(q) != 0.0f) fail(ref, fmt::format("sample {}: pdf() of a delta light is {}, not 0", i, emitter.pdf(q)));
                else if (!(emitter.eval(q) == 0).all()) fail(ref, fmt::format("sample {}: eval() of a delta light is not 0", i));
                else if (differ(d, q.distance, 1e-5) || (to_light / d - q.wi).norm() > 1e-5f)
                    fail(ref, fmt::format("sample {}: wi and distance {} do not lead to the light (distance {})", i, q.distance, d));
                else {
                    // Inverse square law: weight d^2 is the light's intensity.
                    const double I = double(s.weight.maxCoeff()) * double(d) * double(d);
                    if (intensity < 0) intensity = I;
                    else if (differ(I, intensity, 1e-4))
                        fail(ref, fmt::format("sample {}: weight * d^2 = {:.7g} but {:.7g} elsewhere", i, I, intensity));
                }
                continue;
            }
            if (hidden(setup, q)) continue;  // never shaded: the shadow ray stops it
            const float pdf = emitter.pdf(q);
            if (differ(pdf, s.pdf, SameQuery)) {
                fail(ref, fmt::format("sample {}: sample() says pdf {:.7g}, pdf() says {:.7g}", i, s.pdf, pdf));
                break;
            }
            const Color3f L = emitter.eval(q);
            for (int ch = 0; ch < 3 && out.passed; ++ch)
                if (differ(s.weight[ch], double(L[ch]) / s.pdf, SameQuery))
                    fail(ref, fmt::format("sample {}: weight {} but eval / pdf = {}", i, light_color(s.weight),
                                          light_color(L / s.pdf)));
            if (!out.passed) break;
            if (setup.one_sided && q.n.dot(q.wi) >= 0 && !(L == 0).all()) {
                fail(ref, fmt::format("sample {}: eval() on the back of a one-sided light is {}", i, light_color(L)));
                break;
            }
            // What a BSDF-sampled ray toward the same point finds: the
            // query the integrators' MIS weight is computed from.
            const auto found = found_query(setup, ref.p, q.wi);
            if (!found) continue;  // the ray slipped past an edge
            // Another point along the ray (near an edge, the adjacent face):
            // a different query, with its own density.
            if (setup.accel && ((found->p - q.p).norm() > 1e-5f * (1.0f + q.distance) || found->n.dot(q.n) < 0.999f)) continue;
            if (std::abs(found->n.dot(q.wi)) < 1e-2f) continue;  // edge-on: rounding decides the side
            const float found_pdf = emitter.pdf(*found);
            if (differ(found_pdf, s.pdf, RebuiltQuery)) {
                fail(ref, fmt::format("sample {}: a ray toward the sampled point finds pdf {:.7g}, sample() said {:.7g}", i,
                                      found_pdf, s.pdf));
                break;
            }
            const Color3f found_L = emitter.eval(*found);
            for (int ch = 0; ch < 3 && out.passed; ++ch)
                if (differ(found_L[ch], L[ch], RebuiltQuery))
                    fail(ref, fmt::format("sample {}: a ray toward the sampled point finds radiance {}, eval() of the sample {}",
                                          i, light_color(found_L), light_color(L)));
            if (setup.one_sided && found->n.dot(q.wi) >= 0 && !(found_L == 0).all())
                fail(ref, fmt::format("sample {}: eval() on the back of a one-sided light is {}", i, light_color(found_L)));
        }
        // Directions that miss the light have no density (an escaped query
        // carries no point on it).
        if (setup.emitter->is_environment() || !out.passed) continue;
        sampler.start_stream(setup.references.size() + r);
        for (uint64_t i = 0; i < samples / 4 + 1; ++i) {
            const Vector3f wi = warp::square_to_uniform_sphere(sampler.next_2d());
            if (found_query(setup, ref.p, wi)) continue;
            const float pdf = emitter.pdf(EmitterQuery::escaped(ref.p, wi));
            if (pdf != 0.0f) {
                fail(ref, fmt::format("pdf() of direction ({:.4f}, {:.4f}, {:.4f}), which misses the light, is {:.7g}", wi.x(),
                                      wi.y(), wi.z(), pdf));
                break;
            }
        }
    }
    out.statistic = worst;
    return out;
}

}  // namespace wb::checks
