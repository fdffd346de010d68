#include "validation/checks/emitter_checks.h"

#include "renderer/core/log.h"
#include "renderer/emitters/constant.h"
#include "renderer/emitters/envmap.h"
#include "renderer/emitters/plugin_emitter.h"
#include "renderer/emitters/point.h"
#include "renderer/emitters/zoo/zoo.h"
#include "renderer/shapes/disk.h"
#include "renderer/shapes/primitives.h"
#include "renderer/shapes/sphere.h"
#include "renderer/warps/warps.h"
#include "validation/checks/lobe_domain.h"
#include "validation/checks/variates.h"
#include "validation/stats/latlong_domain.h"
#include "validation/stats/plane_domain.h"

#include <fmt/format.h>

#include <array>
#include <map>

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

// The edges of a mesh that are not a diagonal between two coplanar
// triangles (a rectangle's or a cube face's), in world space.
std::vector<std::pair<Point3f, Point3f>> outline_edges(const MeshData& m, const Transform& to_world) {
    std::map<std::pair<uint32_t, uint32_t>, std::vector<Vector3f>> faces_of_edge;
    for (const auto& t : m.triangles) {
        const Vector3f n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).normalized();
        for (int i = 0; i < 3; ++i) {
            const uint32_t a = t[i], b = t[(i + 1) % 3];
            faces_of_edge[{std::min(a, b), std::max(a, b)}].push_back(n);
        }
    }
    std::vector<std::pair<Point3f, Point3f>> out;
    for (const auto& [edge, normals] : faces_of_edge) {
        if (normals.size() == 2 && normals[0].dot(normals[1]) > 0.9999f) continue;
        out.emplace_back(to_world.apply_point(m.positions[edge.first]), to_world.apply_point(m.positions[edge.second]));
    }
    return out;
}

// The shape's own (possibly buggy) mesh, in [-0.5, 0.5] in x and y, then placed.
std::unique_ptr<TriangleMesh> make_mesh(const std::string& kind, const emitter_zoo::Entry* bug, const Transform& place,
                                        std::vector<std::pair<Point3f, Point3f>>& edges) {
    MeshOptions options;
    MeshData data;
    if (kind == "rectangle") {
        data = make_rectangle();
        options.to_world = place * Transform::scale(Vector3f(0.5f, 0.5f, 1.0f));
    } else if (kind == "cube") {
        data = make_cube();
        options.to_world = place * Transform::scale(Vector3f::Constant(0.5f));
    } else {
        data = make_pyramid();
        options.to_world = place;
    }
    edges = outline_edges(data, options.to_world);
    return bug ? bug->make_shape(std::move(data), options) : emitter_zoo::correct_mesh(std::move(data), options);
}

// A sample's point hidden by another part of the light (a cube's far faces
// behind its near ones): the integrators' shadow ray would discard it. The
// first surface along the ray is the point's own when it is no nearer than
// 1e-4 of the distance and faces the same way (the normals the light
// reports, within 2.6 degrees). A shadow ray stopped 1e-4 short instead counted the points
// of a back face within 1e-4 d behind a near face's edge as visible (a cube
// from 20 sizes away kept 0.3347 of its samples where the pdf integrates
// to 1/3), and 1e-5 short let a sphere's rim, seen edge-on, hide its own
// points (9 per 10^6); the normal tells the two apart: the near face faces
// elsewhere, the rim's entry point is the same surface. A sphere sampled
// from where its samples are the first surface along their rays needs no
// ray at all (ShapeDirectionSampler::samples_first_surface: the ray was
// half of its chi2 test's time). Nor does the correct cube's or pyramid's
// sample where their convexity decides (convex_sight_verdict).
constexpr float HiddenSlack = 1e-4f, SameFacing = 0.999f;

// What the ray would decide for a convex mesh's sample (null: unknown). A
// first surface is found at t = distance (well within the slack) with the
// sample's own normal: not hidden. Behind another face, the ray meets a
// face facing ref before the sample: at t below the slack, or within it on
// a face whose normal differs from the sample's by more than SameFacing
// allows when every two faces do (the cube's: cosine 0): hidden.
std::optional<bool> convex_sight_verdict(const ConvexMeshSight& convex, ConvexMeshSight::Sight sight) {
    switch (sight) {
    case ConvexMeshSight::Sight::FirstSurface: return false;
    case ConvexMeshSight::Sight::BehindOtherFace:
        if (convex.largest_cosine_between_faces() < SameFacing) return true;
        return std::nullopt;
    case ConvexMeshSight::Sight::Unknown: return std::nullopt;
    }
    return std::nullopt;
}

// Nothing hides a sample from ref: a flat light, no scene to hide it, or
// the sphere's rule from where its samples are the first surface.
bool never_hidden_from(const EmitterSetup& setup, const Point3f& ref) {
    return setup.flat || !setup.accel || (setup.correct_sampling && setup.correct_sampling->samples_first_surface(ref));
}

const ConvexMeshSight* convex_sight_of(const EmitterSetup& setup) {
    return setup.convex_sight ? &*setup.convex_sight : nullptr;
}

Ray3f shadow_ray(const EmitterQuery& q) { return Ray3f(q.ref, q.wi, 0.0f, q.distance * (1.0f + HiddenSlack)); }

// The verdict on what the shadow ray found (null: nothing).
bool hidden_by(const EmitterQuery& q, const Intersection* its) {
    if (!its) return false;
    if (its->t < q.distance * (1.0f - HiddenSlack)) return true;
    return EmitterQuery(q.ref, q.wi, *its).n.dot(q.n) < SameFacing;
}

// Without a point (a query that found nothing) a sample is not hidden;
// then where the convex sight decides, no ray is cast.
bool hidden(const EmitterSetup& setup, const EmitterQuery& q) {
    if (never_hidden_from(setup, q.ref) || !std::isfinite(q.distance)) return false;
    if (setup.convex_sight)
        if (const auto known = convex_sight_verdict(*setup.convex_sight, setup.convex_sight->sight(q.ref, q.p, q.n))) return *known;
    Intersection its;
    return hidden_by(q, setup.accel->intersect(shadow_ray(q), its) ? &its : nullptr);
}

// hidden() of the samples with a density, every query's ref being `ref`:
// a convex mesh's sights in one SIMD pass, the rays they do not decide cast
// together (Accel::intersect_n); the others are left 0.
void hidden_n(const EmitterSetup& setup, const Point3f& ref, size_t n, const EmitterQuery* q, const EmitterSample* s,
              uint8_t* out) {
    thread_local std::vector<size_t> cast;
    thread_local std::vector<Ray3f> rays;
    thread_local std::vector<Intersection> found;
    thread_local std::vector<ConvexMeshSight::Sight> sights;
    if (never_hidden_from(setup, ref)) {
        std::fill(out, out + n, uint8_t(0));
        return;
    }
    const ConvexMeshSight* convex = convex_sight_of(setup);
    if (convex) {
        sights.resize(n);
        convex->sights_n(n, ref, &q[0].p, &q[0].n, sizeof(EmitterQuery), sights.data());
    }
    // Each sight's verdict looked up rather than branched on (a cube's
    // samples are seen or behind another face at random): 0 seen, 1
    // hidden, CastRay where only a ray decides.
    constexpr uint8_t CastRay = 2;
    std::array<uint8_t, 3> verdict_of_sight{CastRay, CastRay, CastRay};
    if (convex)
        for (const auto sight : {ConvexMeshSight::Sight::FirstSurface, ConvexMeshSight::Sight::BehindOtherFace,
                                 ConvexMeshSight::Sight::Unknown}) {
            const auto known = convex_sight_verdict(*convex, sight);
            verdict_of_sight[size_t(sight)] = known ? uint8_t(*known) : CastRay;
        }
    const ConvexMeshSight::Sight* sight_of = sights.data();
    for (size_t i = 0; i < n; ++i) {
        // A sample without a density, or without a point (as in hidden()),
        // is not hidden.
        const bool has_point = (s[i].pdf > 0) & std::isfinite(q[i].distance);
        const uint8_t verdict = convex ? verdict_of_sight[size_t(sight_of[i])] : CastRay;
        out[i] = has_point ? verdict : 0;
    }
    cast.clear();
    rays.clear();
    for (size_t i = 0; i < n; ++i)
        if (out[i] == CastRay) {
            cast.push_back(i);
            rays.push_back(shadow_ray(q[i]));
        }
    if (cast.empty()) return;
    found.resize(cast.size());
    setup.accel->intersect_n(cast.size(), rays.data(), found.data());
    for (size_t k = 0; k < cast.size(); ++k) out[cast[k]] = hidden_by(q[cast[k]], found[k].shape ? &found[k] : nullptr);
}

// What a ray from ref along wi finds on the light, as the integrators build
// it (DirectLighting::on_surface, in_environment); nothing on a miss.
std::optional<EmitterQuery> found_query(const EmitterSetup& setup, const Point3f& ref, const Vector3f& wi) {
    if (setup.direction_queries) return PluginEmitter::query(ref, wi);
    if (setup.emitter->is_environment()) return EmitterQuery::escaped(ref, wi);
    if (!setup.accel) return std::nullopt;
    Intersection its;
    if (!setup.accel->intersect(Ray3f(ref, wi, 0.0f, Infinity), its)) return std::nullopt;
    return EmitterQuery(ref, wi, its);
}

double light_relative_difference(double a, double b) {
    const double scale = std::max({std::abs(a), std::abs(b), 1e-30});
    return std::abs(a - b) / scale;
}

std::string light_color(const Color3f& c) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", c.x(), c.y(), c.z()); }

// A light that answers any direction (EmitterSetup::direction_queries): a
// direction with radiance but no density is light the sampler never draws,
// so light sampling alone would miss it (a biased estimate). Uniform
// directions, in stream `sampler` is at.
template <typename Fail>
void check_unsampled_radiance(const EmitterSetup& setup, const ReferencePoint& ref, uint64_t directions,
                              IndependentSampler& sampler, Fail&& fail) {
    if (setup.emitter->is_delta()) return;
    for (uint64_t i = 0; i < directions; ++i) {
        const EmitterQuery q = PluginEmitter::query(ref.p, warp::square_to_uniform_sphere(sampler.next_2d()));
        const Color3f L = setup.emitter->eval(q);
        const float pdf = setup.emitter->pdf(q);
        if ((L > 0).any() && !(pdf > 0)) {
            fail(ref, fmt::format("direction ({:.4f}, {:.4f}, {:.4f}) has radiance {} but pdf {:.7g}: sample() never "
                                  "draws light that eval() sees there", q.wi.x(), q.wi.y(), q.wi.z(), light_color(L), pdf));
            return;
        }
    }
}

// The width of the plane chart (stats/plane_domain.h) that puts the
// light's outline a hair inside the cells along it rather than exactly on
// their boundary: a sample on the edge, its direction rounded to float
// (~6e-8), may cross the boundary on the plane by that error times
// 1 / sin(elevation) (x38 at 1.5 degrees, ~1.5e-6 in the parameter) and
// would fall in a cell that expects nothing, a hard failure (seen at
// Inside = 0 for every seed). Inside the cell, the edge lies beyond the
// cubature's outermost points, which integrate that cell as if the light
// filled it: at Inside = 1e-4 the rectangle's pdf integrated to 1.00126 and
// the disk's to 1.0004 (the tolerance is 1.5e-4); at 5e-6, 1.000063 and
// 1.000020, and 10^6-sample tests from 1.5 and 0.1 degrees above the
// rectangle passed for seeds 1-6 (p 0.15-0.87).
double plane_chart_width(const LightPlane& plane) {
    constexpr double Inside = 5e-6, Pi_ = 3.14159265358979323846;  // in the parameter (a cell is 0.025 or 0.05)
    const double extent = plane.half_extent;
    // Polar: the rim rho = extent at y = 1/2 - Inside, y = rho^2 / (rho^2 + w^2).
    if (plane.polar) return extent * std::sqrt((0.5 + Inside) / (0.5 - Inside));
    // Cartesian: the sides a = +-extent at 1/2 +- (1/4 - Inside), a = w tan(pi (p - 1/2)).
    return extent / std::tan(Pi_ * (0.25 - Inside));
}

// The chi2 case's sample: the emitter's sample_n (SIMD where it has a
// batched form), or the setup's batched forms (a plugin's, a Python
// light's), the variates drawn in the order the one-query form takes them;
// a sample whose point the light itself hides is absorbed (hidden()).
stats::SampleBatchFunction batched_sample(const std::shared_ptr<const EmitterSetup>& setup, const Point3f& o) {
    return [setup, o](IndependentSampler& sampler, size_t n, stats::SampleColumns& out) {
        thread_local std::vector<Point2f> u;
        thread_local std::vector<EmitterQuery> q;
        thread_local std::vector<EmitterSample> s;
        thread_local std::vector<uint8_t> hidden;
        thread_local std::vector<float> x, y, z;
        u.resize(n);
        s.resize(n);
        hidden.resize(n);
        q.assign(n, EmitterQuery(o));
        draw_variates(sampler, n, nullptr, u.data());
        if (setup->batches) setup->batches->sample_n(n, q.data(), u.data(), s.data());
        else setup->emitter->sample_n(n, q.data(), u.data(), s.data());
        hidden_n(*setup, o, n, q.data(), s.data(), hidden.data());
        // Columns through local pointers: a store through a uint8_t pointer
        // may alias anything, so reading the vectors themselves in the loop
        // would reload their data pointers on every sample.
        for (auto* column : {&x, &y, &z}) column->resize(n);
        const EmitterQuery* queries = q.data();
        const EmitterSample* samples = s.data();
        float *px = x.data(), *py = y.data(), *pz = z.data();
        uint8_t* kept = hidden.data();
        for (size_t i = 0; i < n; ++i) {
            px[i] = queries[i].wi.x(), py[i] = queries[i].wi.y(), pz[i] = queries[i].wi.z();
            kept[i] = samples[i].pdf > 0 && !kept[i];
        }
        out.set_points(n, px, py, pz, kept);
    };
}

// emitter_solid_angle_pdf of n directions from `ref` for a light found by
// rays (found_query's accel case): the rays cast together
// (Accel::intersect_n), then each hit's density.
void ray_traced_pdfs(const EmitterSetup& setup, const Point3f& ref, size_t n, const Vec3* d, double* out) {
    thread_local std::vector<Ray3f> rays;
    thread_local std::vector<Intersection> found;
    rays.resize(n);
    found.resize(n);
    for (size_t i = 0; i < n; ++i) rays[i] = Ray3f(ref, d[i].cast<float>().normalized(), 0.0f, Infinity);
    setup.accel->intersect_n(n, rays.data(), found.data());
    for (size_t i = 0; i < n; ++i)
        out[i] = found[i].shape ? double(setup.emitter->pdf(EmitterQuery(ref, rays[i].d, found[i]))) : 0.0;
}

// Its pdf: a plugin's batched pdf_n for a light that answers any direction,
// an environment's pdf_n, else what a ray from o finds, one direction at a
// time.
stats::PdfBatchFunction batched_pdf(const std::shared_ptr<const EmitterSetup>& setup, const Point3f& o) {
    const bool environment = !setup->direction_queries && setup->emitter->is_environment();
    if (!setup->batches && !environment && !setup->direction_queries && setup->accel)
        return [setup, o](size_t n, const Vec3* d, double* out) { ray_traced_pdfs(*setup, o, n, d, out); };
    if (!setup->batches && !environment)
        return [setup, o](size_t n, const Vec3* d, double* out) {
            for (size_t i = 0; i < n; ++i) out[i] = emitter_solid_angle_pdf(*setup, o, d[i].cast<float>().normalized());
        };
    return [setup, o, environment](size_t n, const Vec3* d, double* out) {
        std::vector<EmitterQuery> q(n);
        for (size_t i = 0; i < n; ++i) {
            const Vector3f wi = d[i].cast<float>().normalized();
            q[i] = environment ? EmitterQuery::escaped(o, wi) : PluginEmitter::query(o, wi);
        }
        std::vector<float> pdf(n);
        if (setup->batches) setup->batches->pdf_n(n, q.data(), pdf.data());
        else setup->emitter->pdf_n(n, q.data(), pdf.data());
        std::copy(pdf.begin(), pdf.end(), out);
    };
}

}  // namespace

const std::vector<std::string>& emitter_kinds() {
    static const std::vector<std::string> kinds = {"sphere", "rectangle", "disk", "mesh", "cube", "point", "constant",
                                                   "envmap", "envmap_black_rows", "envmap_1x1"};
    return kinds;
}

namespace {

// The sun of the "envmap" test map: one texel of the 64 x 32 image, 10^4
// times the sky's luminance beside it.
constexpr int SunColumn = 40, SunRow = 10, SkyWidth = 64, SkyHeight = 32;
constexpr float SunContrast = 1e4f;

bool is_envmap_kind(const std::string& kind) { return kind.rfind("envmap", 0) == 0; }

}  // namespace

EnvmapTexels envmap_test_texels(const std::string& kind) {
    EnvmapTexels t;
    auto fill = [&](int w, int h, auto&& colour) {
        Image image(w, h, RgbChannels);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) image.set_color(x, y, colour(x, y));
        t = envmap_texels(image);
    };
    if (kind == "envmap") {
        auto sky = [](int x, int y) -> Color3f {
            const float v = float(y) / float(SkyHeight - 1), u = float(x) / SkyWidth;
            if (v > 0.5f) return Color3f(0.3f, 0.2f, 0.1f) * (1.2f - v);  // the ground
            return Color3f(0.3f + 0.5f * v, 0.5f + 0.3f * v, 1.0f) * (0.6f + 0.4f * std::sin(2 * Pi * u));
        };
        fill(SkyWidth, SkyHeight, [&](int x, int y) -> Color3f {
            if (x != SunColumn || y != SunRow) return sky(x, y);
            const Color3f sun(1.0f, 0.9f, 0.75f);
            return sun * (SunContrast * luminance(sky(x, y)) / luminance(sun));
        });
    } else if (kind == "envmap_black_rows") {
        fill(16, 8, [](int x, int y) -> Color3f {
            if (y <= 2 || y == 5 || y == 6) return Color3f(0, 0, 0);
            return Color3f(0.2f + 0.1f * float(x % 5), 0.5f, 0.1f * float(y));
        });
    } else if (kind == "envmap_1x1") {
        fill(1, 1, [](int, int) { return Color3f(0.4f, 0.7f, 0.2f); });
    } else {
        throw InputError(fmt::format("unknown environment map kind '{}': expected envmap, envmap_black_rows or envmap_1x1", kind));
    }
    return t;
}

// The direction of the sun texel's sample: u = (x + 1/2) / W, v = y / (H - 1).
Vector3f envmap_sun() {
    return EnvmapEmitter::uv_to_direction({(SunColumn + 0.5f) / SkyWidth, float(SunRow) / float(SkyHeight - 1)});
}

namespace {

// Grazing: 1.5 degrees above the plane of a flat light, two sizes from its
// centre (outside it), off both axes.
Point3f grazing_point() {
    const float elevation = deg_to_rad(1.5f), azimuth = deg_to_rad(200.0f), d = 2.0f;
    return {d * std::cos(azimuth), d * std::sin(azimuth), d * std::tan(elevation)};
}

const emitter_zoo::Entry* find_zoo_entry(const std::vector<emitter_zoo::Entry>& entries, const std::string& zoo,
                                         const std::string& kind) {
    if (zoo.empty()) return nullptr;
    for (const auto& e : entries)
        if (e.name == zoo) {
            if (e.shape != kind) throw InputError(fmt::format("emitter zoo entry '{}' is a {} light, not a {}", zoo, e.shape, kind));
            return &e;
        }
    throw InputError(fmt::format("no emitter zoo entry '{}'", zoo));
}

// The disk's rim as a polygon, for the outline.
std::vector<std::pair<Point3f, Point3f>> circle_edges(const LightPlane& plane) {
    std::vector<std::pair<Point3f, Point3f>> out;
    const int segments = 96;
    auto at = [&](int i) {
        const float a = 2 * Pi * float(i) / segments;
        return Point3f(plane.origin + plane.half_extent * (std::cos(a) * plane.e1 + std::sin(a) * plane.e2));
    };
    for (int i = 0; i < segments; ++i) out.emplace_back(at(i), at(i + 1));
    return out;
}

}  // namespace

std::shared_ptr<EmitterSetup> make_emitter_setup(const std::string& kind, const std::string& zoo,
                                                 const EmitterPlacement& placement) {
    auto s = std::make_shared<EmitterSetup>();
    s->kind = kind;
    s->zoo = zoo;
    const std::vector<emitter_zoo::Entry> entries = zoo.empty() ? std::vector<emitter_zoo::Entry>{} : emitter_zoo::catalog();
    const emitter_zoo::Entry* bug = find_zoo_entry(entries, zoo, kind);
    const Transform place = Transform::rotate(Vector3f(1, 0, 0), placement.tilt_deg) * Transform::scale(Vector3f::Constant(placement.size));
    const Vector3f out = toward(0.3f, 0.5f, 0.8f);
    const LightPlane base_plane{Point3f(0, 0, 0), Vector3f(1, 0, 0), Vector3f(0, 1, 0), 0.5f, kind == "disk"};
    if (kind == "sphere") {
        s->shape = std::make_unique<Sphere>(place.apply_point(Point3f(0, 0, 0)), 0.5f * placement.size, false);
        s->radius = 0.5f * placement.size;
        // Far: the light is 1.4 degrees wide; close: one radius off the
        // surface; inside: area sampling of the whole sphere.
        // Inside, every point of the light is seen from its back.
        s->references = {{"far", 20.0f * out}, {"close", 1.0f * out}, {"inside", {0.1f, 0.2f, -0.15f}, true}};
        s->correct_sampling.emplace(*s->shape);
    } else if (kind == "rectangle" || kind == "mesh" || kind == "disk") {
        if (kind == "disk") s->shape = std::make_unique<Disk>(place * Transform::scale(Vector3f::Constant(0.5f)), false);
        else s->shape = make_mesh(kind, bug, place, s->edges);
        s->plane = base_plane;
        // Grazing: 1.5 degrees above the plane. In a chart centred on the
        // light it is a sliver whose outline the cubature does not resolve
        // within its budget (at 2.4 degrees the pdf integrated to 0.9976, at
        // 5.7 degrees chi2 rejected 1 seed in 3 by integration error), so
        // flat lights are binned there in the chart of their own plane,
        // whose cell boundaries are the rectangle's sides or the disk's rim
        // (stats/plane_domain.h). The mesh's faces are not in one plane:
        // seen from its base plane the pyramid is no sliver (0.2 high), and
        // the centred chart is kept.
        const bool flat = kind != "mesh";
        s->flat = flat;
        s->references = {{"far", 20.0f * out, false, kind == "disk"},
                         {"close", 0.7f * toward(0.2f, -0.3f, 0.9f), false, kind == "disk"},
                         {"grazing", grazing_point(), false, flat},
                         {"back", {0.2f, -0.3f, -0.8f}, true, kind == "disk"}};
    } else if (kind == "cube") {
        s->shape = make_mesh(kind, bug, place, s->edges);
        s->references = {{"far", 20.0f * out}, {"close", 1.0f * out}, {"inside", {0.1f, 0.2f, -0.15f}, true}};
    } else if (kind == "point") {
        s->centre = Point3f(0.1f, 0.2f, 0.3f);
        s->emitter = std::make_unique<PointEmitter>(s->centre, Radiance);
        s->references = {{"far", s->centre + 20.0f * out}, {"close", s->centre + 0.5f * out}};
    } else if (kind == "constant") {
        s->emitter = std::make_unique<ConstantEmitter>(Radiance, 1.0f);
        s->references = {{"origin", {0, 0, 0}}};
    } else if (is_envmap_kind(kind)) {
        const EnvmapTexels texels = envmap_test_texels(kind);
        if (bug) s->emitter = bug->make_environment(texels);
        else s->emitter = std::make_unique<EnvmapEmitter>(texels, 1.0f, Transform(), 1.0f);
        s->references = {{"origin", {0, 0, 0}}};
        if (kind == "envmap") s->sun = envmap_sun();
        EmitterSetup::TexelGrid grid = texel_grid_of(texels);
        // The sun's texel weighs in the four cells it is a corner of; one
        // cell of sky around them.
        if (kind == "envmap") grid.focus = std::array{SunColumn - 2, SunColumn + 2, SunRow - 2, SunRow + 2};
        s->texel_grid = grid;
    } else {
        throw InputError(fmt::format("unknown emitter kind '{}': expected sphere, rectangle, disk, mesh, cube, point, constant, "
                                     "envmap, envmap_black_rows or envmap_1x1",
                                     kind));
    }
    if (s->shape) {
        // The reference points were given for the light of size 1, untilted.
        for (ReferencePoint& r : s->references) r.p = place.apply_point(r.p);
        if (s->plane) {
            LightPlane& pl = *s->plane;
            pl.origin = place.apply_point(pl.origin);
            pl.e1 = place.apply_vector(pl.e1).normalized();
            pl.e2 = place.apply_vector(pl.e2).normalized();
            pl.half_extent *= placement.size;
            if (kind == "disk") s->edges = circle_edges(pl);
        }
        s->centre = place.apply_point(Point3f(0, 0, 0));
        if (bug && kind != "sphere") {
            s->emitter = bug->make_emitter(*s->shape, Radiance);
        } else {
            s->emitter = emitter_zoo::correct_area_emitter(*s->shape, Radiance);
        }
        s->accel = std::make_unique<Accel>(std::vector<const Shape*>{s->shape.get()});
        s->one_sided = true;
        if (const auto* mesh = dynamic_cast<const TriangleMesh*>(s->shape.get()); mesh && !bug)
            s->convex_sight = ConvexMeshSight::of(*mesh);
    }
    return s;
}

ReferencePoint reference_point(const EmitterSetup& setup, float distance, float theta_deg, float phi_deg) {
    ReferencePoint r;
    r.name = "view";
    r.p = setup.centre + distance * spherical_direction(deg_to_rad(theta_deg), deg_to_rad(phi_deg));
    if (setup.plane) {
        const Vector3f n = setup.plane->e1.cross(setup.plane->e2);
        const Vector3f d = (r.p - setup.plane->origin).normalized();
        const float height = n.dot(d);
        r.behind = height < 0;
        // Flat lights within 10 degrees of their plane: its chart.
        r.plane_chart = setup.kind != "mesh" && (setup.kind == "disk" || std::abs(height) < std::sin(deg_to_rad(10.0f)));
    } else if (setup.accel && (setup.kind == "sphere" || setup.kind == "cube")) {
        // Inside a closed light: a ray toward the centre meets the far wall
        // from behind, and so does every direction.
        const Vector3f to_centre = setup.centre - r.p;
        const Vector3f d = to_centre.norm() > 0 ? Vector3f(to_centre.normalized()) : Vector3f(0, 0, 1);
        const auto hit = found_query(setup, r.p, d);
        r.behind = hit && hit->n.dot(d) > 0;
    }
    return r;
}

EmitterView make_emitter_view(const std::string& name, const EmitterPlacement& placement, float distance, float theta_deg,
                              float phi_deg) {
    std::string kind = name, zoo;
    if (name.rfind("zoo/", 0) == 0) {
        zoo = name.substr(4);
        kind.clear();
        for (const auto& e : emitter_zoo::catalog())
            if (e.name == zoo) kind = e.shape;
        if (kind.empty()) throw InputError(fmt::format("no emitter zoo entry '{}'", zoo));
    }
    if (!(placement.size > 0) || !(distance > 0))
        throw InputError(fmt::format("emitter {}: size and distance must be positive, got {} and {}", name, placement.size, distance));
    auto setup = make_emitter_setup(kind, zoo, placement);
    EmitterView view;
    view.ref = reference_point(*setup, distance, theta_deg, phi_deg);
    setup->references = {view.ref};
    view.setup = std::move(setup);
    return view;
}

std::vector<std::string> emitter_names() {
    std::vector<std::string> names = emitter_kinds();
    for (const auto& e : emitter_zoo::catalog()) names.push_back("zoo/" + e.name);
    return names;
}

std::optional<EmitterDirection> sample_emitter_direction(const EmitterSetup& setup, const Point3f& ref, const Point2f& u) {
    EmitterQuery q(ref);
    const EmitterSample s = setup.emitter->sample(q, u);
    if (!(s.pdf > 0) || hidden(setup, q)) return std::nullopt;
    return EmitterDirection{q.wi, s.weight};
}

double emitter_solid_angle_pdf(const EmitterSetup& setup, const Point3f& ref, const Vector3f& wi) {
    const auto q = found_query(setup, ref, wi);
    return q ? double(setup.emitter->pdf(*q)) : 0.0;
}

EmitterSetup::TexelGrid texel_grid_of(const EnvmapTexels& texels) {
    // One cell per texel and the next row (EnvmapEmitter::cell_weights).
    return {texels.width, texels.height - 1, 0.5f / float(texels.width), std::nullopt};
}

std::shared_ptr<const stats::Domain> texel_aligned_domain(const EmitterSetup::TexelGrid& g) {
    auto u_edge = [&](int column) { return double(column) / g.columns + g.u_offset; };
    auto v_edge = [&](int row) { return double(row) / g.rows; };
    std::vector<double> u_edges, v_edges;
    for (int x = 0; x < g.columns; ++x) u_edges.push_back(u_edge(x));
    for (int y = 0; y <= g.rows; ++y) v_edges.push_back(v_edge(y));
    std::optional<stats::LatLongFocus> focus;
    if (g.focus) {
        const auto [x0, x1, y0, y1] = *g.focus;
        focus = stats::LatLongFocus{u_edge(x0), u_edge(x1), v_edge(y0), v_edge(y1), 0.5};
    }
    return stats::make_latlong_domain(std::move(u_edges), std::move(v_edges), focus);
}

Chi2Case make_emitter_case(std::shared_ptr<const EmitterSetup> setup, const ReferencePoint& ref, uint64_t seed) {
    Chi2Case c;
    c.name = fmt::format("emitter {} ref={}", setup->label(), ref.name);
    const Point3f o = ref.p;
    c.sample = batched_sample(setup, o);
    c.pdf = batched_pdf(setup, o);
    if (setup->texel_grid) {
        c.domain = texel_aligned_domain(*setup->texel_grid);
    } else if (setup->sun) {
        c.domain = make_cone_domain(c.sample, setup->sun->cast<double>(), Resolution, seed);
    } else if (setup->emitter->is_environment()) {
        c.domain = stats::make_sphere_domain();
    } else if (ref.plane_chart && setup->plane) {
        const LightPlane& pl = *setup->plane;
        c.domain = stats::make_plane_domain(o.cast<double>(), pl.origin.cast<double>(), pl.e1.cast<double>(), pl.e2.cast<double>(),
                                            plane_chart_width(pl), pl.polar ? stats::PlaneChart::Polar : stats::PlaneChart::Cartesian);
    } else {
        const Vec3 centre = (setup->centre - o).cast<double>().normalized();
        c.domain = make_cone_domain(c.sample, centre, Resolution, seed);
    }
    set_resolution(c, Resolution);
    // A ray that misses the light finds no density: the pdf drops to zero
    // along the light's outline, which crosses the cells of every chart.
    c.resolve_edges = true;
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
    // A light that answers directions (direction_queries) re-derives its
    // pdf and radiance from the float wi (an envmap: through acos/atan2 to
    // a texel), not from the sampled state: Mitsuba's envmap differs from
    // its own sample by 1.1e-5 there (1.873823 vs 1.873844), rounding.
    constexpr double SameQuery = 1e-5, RebuiltQuery = 1e-3, DirectionQuery = 1e-4;
    const double same_query = setup.direction_queries ? DirectionQuery : SameQuery;
    double intensity = -1;  // delta lights: weight * d^2, the same from every point
    uint64_t slipped = 0;    // samples whose direction pdf() and eval() find outside the light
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
                else if (!std::isfinite(q.distance)) {
                    // A directional light: nothing to lead to, no inverse square law.
                } else if (differ(d, q.distance, 1e-5) || (to_light / d - q.wi).norm() > 1e-5f)
                    fail(ref, fmt::format("sample {}: wi and distance {} do not lead to the light (distance {})", i, q.distance, d));
                else if (setup.kind == "point") {
                    // Inverse square law: weight d^2 is the light's intensity.
                    const double I = double(s.weight.maxCoeff()) * double(d) * double(d);
                    if (intensity < 0) intensity = I;
                    else if (differ(I, intensity, 1e-4))
                        fail(ref, fmt::format("sample {}: weight * d^2 = {:.7g} but {:.7g} elsewhere", i, I, intensity));
                }
                continue;
            }
            if (hidden(setup, q)) continue;  // never shaded: the shadow ray stops it
            // Behind a one-sided light nothing is emitted toward ref: a
            // sample there that carries light is light from the back.
            if (ref.behind && !(s.weight == 0).all()) {
                fail(ref, fmt::format("sample {}: weight {} from behind a one-sided light", i, light_color(s.weight)));
                break;
            }
            const float pdf = emitter.pdf(q);
            // A light that answers directions re-finds its outline from the
            // float wi: a sample on the rim may round just outside it, where
            // pdf() and eval() both (rightly) say 0. Rare for a correct light;
            // counted, and too many fail below.
            if (setup.direction_queries && pdf == 0.0f && (emitter.eval(q) == 0).all()) {
                ++slipped;
                continue;
            }
            if (differ(pdf, s.pdf, same_query)) {
                fail(ref, fmt::format("sample {}: sample() says pdf {:.7g}, pdf() says {:.7g}", i, s.pdf, pdf));
                break;
            }
            const Color3f L = emitter.eval(q);
            for (int ch = 0; ch < 3 && out.passed; ++ch)
                if (differ(s.weight[ch], double(L[ch]) / s.pdf, same_query))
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
        if (setup.direction_queries && out.passed) check_unsampled_radiance(setup, ref, samples / 4 + 1, sampler, fail);
        // Directions that miss the light have no density (an escaped query
        // carries no point on it).
        if (setup.emitter->is_environment() || setup.direction_queries || !out.passed) continue;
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
    // One sample in a thousand is far more than rounding at a rim explains
    // (a band of ~1e-7 of the outline's angular size).
    const uint64_t slip_limit = 2 + out.samples / 1000;
    if (out.passed && slipped > slip_limit) {
        out.passed = false;
        out.reason = fmt::format("{} of {} samples have directions where pdf() and eval() are 0 (more than the {} that "
                                 "rounding at the light's rim explains)", slipped, out.samples, slip_limit);
    }
    out.statistic = worst;
    return out;
}

}  // namespace wb::checks
