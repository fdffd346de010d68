// Checks of light sampling: every emitter and shape the renderer can make
// emissive, sampled from reference points around it. chi2 of the directions
// sample() draws against pdf() in solid angle, the density the integrators
// use for MIS (found, like theirs, through a ray that hits the light), on a
// warped sphere centred on the light (a small or distant light is a sharp
// lobe); and consistency of sample/eval/pdf. See docs/validation.md.
#pragma once

#include "renderer/emitters/emitter.h"
#include "renderer/emitters/envmap.h"
#include "renderer/emitters/shape_sampling.h"
#include "renderer/shapes/accel.h"
#include "renderer/shapes/convex_mesh.h"
#include "validation/checks/bsdf_checks.h"
#include "validation/checks/chi2_case.h"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wb::checks {

// Light sampling is chi2-tested with at most 10^5 samples at every level:
// at 10^6 the cubature of polygonal lights' outlines (not converged within
// the cell budget) is no longer far below the counts' noise (seed 2 of the
// default level: p 4.8e-5 for the mesh, 3.3e-4 for the rectangle, and one
// sample in a cell integrated to zero); at 10^5, 0 of 50 correct tests
// had p < 0.01 over 10 seeds (docs/validation.md).
constexpr uint64_t EmitterChi2Samples = 100'000;

// A point from which the light is sampled.
struct ReferencePoint {
    std::string name;  // "far", "close", "grazing", "inside", "back" (and "origin" for the environment)
    Point3f p{0, 0, 0};
    // Behind a one-sided flat light (or every face of an open mesh), or
    // inside a closed one: every sample must carry zero weight.
    bool behind = false;
    // chi2 in the chart of the light's plane (EmitterSetup::plane) rather
    // than on the sphere centred on the light: a grazing view of a flat
    // light, whose outline the centred chart cannot resolve.
    bool plane_chart = false;
};

// The plane a flat light lies in, with the chart whose cell boundaries
// follow its outline (stats/plane_domain.h): the rectangle's sides at
// +-half_extent along (e1, e2), the disk's rim at radius half_extent.
struct LightPlane {
    Point3f origin{0, 0, 0};
    Vector3f e1{1, 0, 0}, e2{0, 1, 0};  // the light's normal is e1 x e2
    float half_extent = 0.5f;
    bool polar = false;
};

// How large the light is and how it is turned; the suite's lights are the
// defaults (the GUI's sliders change them).
struct EmitterPlacement {
    float size = 1;      // the sphere's diameter, the side of the rectangle, mesh and cube, the disk's diameter
    float tilt_deg = 0;  // rotation about the x axis
};

// One light, alone in its own ray-query structure.
struct EmitterSetup {
    std::string kind;  // "sphere", "rectangle", "disk", "mesh", "cube", "point", "constant", "envmap", "envmap_black_rows", "envmap_1x1"
    std::string zoo;   // the emitter zoo entry it carries, empty when correct
    std::unique_ptr<Shape> shape;  // null for point and constant
    std::unique_ptr<Accel> accel;  // over `shape` only
    std::unique_ptr<Emitter> emitter;
    Point3f centre{0, 0, 0};  // of the light (directions toward it centre the domain)
    bool one_sided = false;   // area lights emit toward their normal only
    float radius = 0;         // of a sphere light
    std::optional<LightPlane> plane;  // flat lights (rectangle, disk) and the mesh's base
    // The light lies in one plane (rectangle, disk): no point of it is
    // behind another from anywhere, so hidden() casts no ray.
    bool flat = false;
    // The sampling rule of the light when it is the correct area light's
    // own (the sphere: no zoo entry derives from it): from the points where
    // its samples are the first surface along their rays
    // (ShapeDirectionSampler::samples_first_surface), hidden() casts no ray.
    std::optional<ShapeDirectionSampler> correct_sampling;
    // The correct cube's and pyramid's (no zoo entry's: its mesh or its
    // sampling may be the bug): what their convexity proves about a
    // sample's sight (renderer/shapes/convex_mesh.h), so that hidden()
    // casts no ray where geometry decides.
    std::optional<ConvexMeshSight> convex_sight;
    // The light's edges in world space (polygon sides, the disk's rim as a
    // polygon): what the workbench draws as its outline.
    std::vector<std::pair<Point3f, Point3f>> edges;
    std::vector<ReferencePoint> references;
    // Environment maps with a sun: its direction, on which the chi2 centres
    // a warped sphere (the sharp-lobe domain) rather than binning the plain
    // one, when the map has no texel_grid (below) to bin on.
    std::optional<Vector3f> sun;
    // Built-in environment maps: their sampling distribution's cells
    // (columns x rows over (u, v), offset by half a texel in u) and, with a
    // sun, the cells around it. The chi2 bins them in the lat-long chart
    // where that density is constant per cell (stats/latlong_domain.h),
    // with the sun's cells spread over half the columns and rows.
    struct TexelGrid {
        int columns = 0, rows = 0;
        float u_offset = 0;
        std::optional<std::array<int, 4>> focus;  // first column, end column, first row, end row
    };
    std::optional<TexelGrid> texel_grid;
    // The emitter answers eval and pdf from (ref, wi) alone, with no shape
    // for a ray to find (a plugin's light, a Python one): every direction
    // is a query of it (PluginEmitter::query).
    bool direction_queries = false;
    // Batched forms of the emitter's sample and pdf (a plugin's, a Python
    // light's) for the chi2 test, which then samples and integrates in whole
    // batches; unset: one query at a time.
    struct Batches {
        std::function<void(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out)> sample_n;
        std::function<void(size_t n, const EmitterQuery* q, float* out)> pdf_n;
    };
    std::optional<Batches> batches;
    std::string label() const { return zoo.empty() ? kind : "zoo/" + zoo; }
};

// The kinds above, in suite order.
const std::vector<std::string>& emitter_kinds();

// The environment maps of the envmap kinds (scale 1, to_world identity):
// "envmap" a 64 x 32 sky (blue above, brown below the horizon) with a
// 1-texel sun at 10^4 times the sky's luminance; "envmap_black_rows" 16 x 8
// with its top three and two lower rows black; "envmap_1x1" one texel
// (padded to 2 x 3, as Mitsuba pads). The sun's direction: envmap_sun().
EnvmapTexels envmap_test_texels(const std::string& kind);
Vector3f envmap_sun();

// Builds the light of `kind` (a sphere of radius 0.5 at the origin; the
// rectangle, the mesh and the cube span [-0.5, 0.5] in x and y, the disk
// has radius 0.5 in z = 0; the mesh is an off-centre pyramid whose four
// triangles differ in area), scaled by placement.size and turned by
// placement.tilt_deg, with its reference points (placed with it). `zoo`
// names an entry of renderer/emitters/zoo whose shape is `kind`. InputError
// for unknown names.
std::shared_ptr<EmitterSetup> make_emitter_setup(const std::string& kind, const std::string& zoo = "",
                                                 const EmitterPlacement& placement = {});

// The point at `distance` from the light's centre in the direction of
// elevation theta_deg (from +z, the untilted light's normal) and azimuth
// phi_deg, named "view": behind when it is on the back of a flat light or
// inside a sphere or cube light, and
// binned in the light's plane chart when it sees a flat light within 10
// degrees of its plane (where the centred chart does not resolve it).
ReferencePoint reference_point(const EmitterSetup& setup, float distance, float theta_deg, float phi_deg);

// A light of the workbench and of `warpbench chi2 --emitter`: `name` is a
// kind or "zoo/ENTRY" (the entry's kind), placed, seen from the single
// reference point reference_point(distance, theta, phi), which is also the
// setup's only reference (so check_emitter_consistency tests that point).
struct EmitterView {
    std::shared_ptr<const EmitterSetup> setup;
    ReferencePoint ref;
};
EmitterView make_emitter_view(const std::string& name, const EmitterPlacement& placement, float distance, float theta_deg,
                              float phi_deg);
// The kinds, then "zoo/ENTRY" for every emitter zoo entry.
std::vector<std::string> emitter_names();

// The direction sample() draws from `ref` for the variates u, as the chi2
// test counts it (shadowed points of the light are absorbed); nothing when
// the sample is unusable. weight: the sample's weight.
struct EmitterDirection {
    Vector3f wi = Vector3f::Zero();
    Color3f weight = Color3f::Zero();
};
std::optional<EmitterDirection> sample_emitter_direction(const EmitterSetup& setup, const Point3f& ref, const Point2f& u);
// pdf() in solid angle of the direction wi from ref, through the query a ray
// along it finds on the light (as the integrators' MIS weight does); 0 on a miss.
double emitter_solid_angle_pdf(const EmitterSetup& setup, const Point3f& ref, const Vector3f& wi);

// The cells of an environment map's sampling distribution (one per texel
// and the next row, half a texel into the image: EnvmapEmitter::cell_weights).
EmitterSetup::TexelGrid texel_grid_of(const EnvmapTexels& texels);
// The lat-long chart of the map's own frame cut on those cells, where a
// correct density times the chart's Jacobian is constant per piece.
std::shared_ptr<const stats::Domain> texel_aligned_domain(const EmitterSetup::TexelGrid& grid);

// chi2 of the directions sample() draws from `ref` against pdf(); samples
// whose point is hidden behind another part of the light (a cube's far
// faces) are absorbed, as the integrators' shadow ray would discard them.
// The domain is the warped sphere centred on the direction toward the
// light, its width from a pilot run (lobe_domain.h); reference points with
// plane_chart: the chart of the light's plane. Environments: the plain sphere.
Chi2Case make_emitter_case(std::shared_ptr<const EmitterSetup> setup, const ReferencePoint& ref, uint64_t seed);

// At every reference point, `samples` light samples: the weight equals
// eval() / pdf (delta lights: intensity / d^2, the same intensity from
// every point), pdf() of the sampled query and of the query a ray toward
// the sampled point finds equals the pdf sample() returned, eval() of the
// back of a one-sided light is 0 and every sample from a point behind it
// has weight 0; and pdf() of directions that miss the light is 0. statistic: the worst relative difference.
CheckOutcome check_emitter_consistency(const EmitterSetup& setup, uint64_t samples, uint64_t seed);

}  // namespace wb::checks
