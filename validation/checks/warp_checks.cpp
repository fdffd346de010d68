#include "validation/checks/warp_checks.h"

#include "renderer/bsdfs/catalog.h"
#include "renderer/core/log.h"
#include "renderer/plugins/plugin_registry.h"
#include "renderer/warps/piecewise_constant_2d.h"
#include "renderer/warps/plugin_warp.h"
#include "renderer/warps/warps.h"
#include "renderer/warps/zoo/warp_zoo.h"
#include "validation/checks/lobe_domain.h"
#include "validation/checks/variates.h"

#include <functional>

namespace wb::checks {
namespace {

using stats::Sample;
using stats::Vec3;

struct WarpArgs {
    float alpha = 0.3f;
    float cos_theta_max = 0.5f;
    Vector3f wi{0, 0, 1};
};

using PlanarWarp = std::function<Point2f(const Point2f&)>;
using PlanarPdf = std::function<float(const Point2f&)>;
using SphericalWarp = std::function<Vector3f(const Point2f&)>;
using SphericalPdf = std::function<float(const Vector3f&)>;

// One-at-a-time warps and pdfs in the batched form of WarpFunctions.
WarpFunctions planar_warp(PlanarWarp warp, PlanarPdf pdf, std::shared_ptr<const stats::Domain> domain) {
    WarpFunctions w;
    w.sample = [warp](size_t n, const Point2f* u, Vec3* out) {
        for (size_t i = 0; i < n; ++i) {
            const Point2f p = warp(u[i]);
            out[i] = Vec3(p.x(), p.y(), 0.0);
        }
    };
    w.pdf = stats::batched([pdf](const Vec3& x) { return double(pdf(Point2f(float(x.x()), float(x.y())))); });
    w.domain = std::move(domain);
    return w;
}

// The float directions a batched warp writes (fill(points)), as the engine's doubles.
template <class Fill>
void double_points(size_t n, Vec3* out, Fill&& fill) {
    std::vector<Vector3f> points(n);
    fill(points.data());
    for (size_t i = 0; i < n; ++i) out[i] = points[i].cast<double>();
}

// A warp with SIMD batches (warps.h's *_n): the batch form of the same formula.
using SphericalWarpBatch = void (*)(size_t n, const Point2f* u, Vector3f* out);

WarpFunctions spherical_warp(SphericalWarp warp, SphericalPdf pdf, SphericalWarpBatch batch = nullptr) {
    WarpFunctions w;
    if (batch) {
        w.sample = [batch](size_t n, const Point2f* u, Vec3* out) {
            double_points(n, out, [&](Vector3f* points) { batch(n, u, points); });
        };
    } else {
        w.sample = [warp](size_t n, const Point2f* u, Vec3* out) {
            for (size_t i = 0; i < n; ++i) out[i] = warp(u[i]).cast<double>();
        };
    }
    w.pdf = stats::batched([pdf](const Vec3& d) { return double(pdf(d.cast<float>())); });
    w.domain = stats::make_sphere_domain();
    return w;
}

// Microfacet normals concentrate around +z: sharp ones are binned in the
// lobe domain centred there. So are visible normals of any roughness: their
// support is cut by the great circle wi.m = 0, which for grazing wi passes
// next to the pole, where (phi, cos theta) cells degenerate into slivers.
WarpFunctions microfacet_case(SphericalWarp warp, SphericalPdf pdf, const WarpArgs& a, bool visible = false) {
    WarpFunctions w = spherical_warp(std::move(warp), std::move(pdf));
    w.lobe_at_pole = a.alpha < SharpLobeAlpha || visible;
    return w;
}

// The piecewise-constant 2D distribution on one of the test images
// (piecewise_test_image), on the unit square. Its 4 x 4 cells share their
// edges with the chi2 grid's (20 x 20), so no cell of the test straddles a
// jump of the density.
WarpFunctions piecewise_case(const std::string& image) {
    auto d = std::make_shared<const warp::PiecewiseConstant2D>(piecewise_test_image(image));
    WarpFunctions w;
    w.sample = [d](size_t n, const Point2f* u, Vec3* out) {
        std::vector<Point2f> points(n);
        d->sample_n(n, u, points.data(), nullptr);
        for (size_t i = 0; i < n; ++i) out[i] = Vec3(points[i].x(), points[i].y(), 0.0);
    };
    w.pdf = stats::batched([d](const Vec3& x) { return double(d->pdf(Point2f(float(x.x()), float(x.y())))); });
    w.domain = stats::make_square_domain();
    return w;
}

struct WarpDefinition {
    std::string name;
    std::function<WarpFunctions(const WarpArgs&)> make;
    bool uses_alpha = false, uses_cap = false, uses_wi = false;
};

// A microfacet warp of alpha (and of wi for visible normals), binned as
// microfacet_case() says; `batch` (may be null) its SIMD form.
using MicrofacetWarpBatch = void (*)(size_t n, const Point2f* u, float alpha, Vector3f* out);

WarpDefinition microfacet_warp(std::string name, Vector3f (*warp)(const Point2f&, float),
                               float (*pdf)(const Vector3f&, float), MicrofacetWarpBatch batch = nullptr) {
    auto make = [warp, pdf, batch](const WarpArgs& a) {
        const float al = a.alpha;
        WarpFunctions w = microfacet_case([=](const Point2f& u) { return warp(u, al); },
                                          [=](const Vector3f& m) { return pdf(m, al); }, a);
        if (batch)
            w.sample = [batch, al](size_t n, const Point2f* u, Vec3* out) {
                double_points(n, out, [&](Vector3f* points) { batch(n, u, al, points); });
            };
        return w;
    };
    return {std::move(name), make, true};
}

using VisibleWarpBatch = void (*)(size_t n, const Point2f* u, const Vector3f& wi, float alpha, Vector3f* out);

WarpDefinition visible_warp(std::string name, Vector3f (*warp)(const Point2f&, const Vector3f&, float),
                            float (*pdf)(const Vector3f&, const Vector3f&, float), VisibleWarpBatch batch = nullptr) {
    auto make = [warp, pdf, batch](const WarpArgs& a) {
        const float al = a.alpha;
        const Vector3f wi = a.wi;
        WarpFunctions w = microfacet_case([=](const Point2f& u) { return warp(u, wi, al); },
                                          [=](const Vector3f& m) { return pdf(m, wi, al); }, a, true);
        if (batch)
            w.sample = [batch, wi, al](size_t n, const Point2f* u, Vec3* out) {
                double_points(n, out, [&](Vector3f* points) { batch(n, u, wi, al, points); });
            };
        return w;
    };
    return {std::move(name), make, true, false, true};
}

const std::vector<WarpDefinition>& definitions() {
    using namespace wb::warp;
    static const std::vector<WarpDefinition> defs = {
        {"square", [](const WarpArgs&) {
             return planar_warp(square_to_uniform_square, square_to_uniform_square_pdf, stats::make_square_domain());
         }},
        {"tent", [](const WarpArgs&) {
             return planar_warp(square_to_tent, square_to_tent_pdf, stats::make_symmetric_square_domain());
         }},
        {"uniform_disk", [](const WarpArgs&) {
             return planar_warp(square_to_uniform_disk, square_to_uniform_disk_pdf, stats::make_disk_domain());
         }},
        {"concentric_disk", [](const WarpArgs&) {
             return planar_warp(square_to_concentric_disk, square_to_concentric_disk_pdf, stats::make_disk_domain());
         }},
        {"uniform_triangle", [](const WarpArgs&) {
             return planar_warp(square_to_uniform_triangle, square_to_uniform_triangle_pdf, stats::make_square_domain());
         }},
        {"uniform_sphere", [](const WarpArgs&) {
             return spherical_warp(square_to_uniform_sphere, square_to_uniform_sphere_pdf, square_to_uniform_sphere_n);
         }},
        {"uniform_hemisphere", [](const WarpArgs&) {
             return spherical_warp(square_to_uniform_hemisphere, square_to_uniform_hemisphere_pdf);
         }},
        {"cosine_hemisphere", [](const WarpArgs&) {
             return spherical_warp(square_to_cosine_hemisphere, square_to_cosine_hemisphere_pdf, square_to_cosine_hemisphere_n);
         }},
        {"uniform_spherical_cap",
         [](const WarpArgs& a) {
             const float m = a.cos_theta_max;
             return spherical_warp([m](const Point2f& u) { return square_to_uniform_spherical_cap(u, m); },
                                   [m](const Vector3f& v) { return square_to_uniform_spherical_cap_pdf(v, m); });
         },
         false, true},
        microfacet_warp("beckmann", square_to_beckmann, square_to_beckmann_pdf, square_to_beckmann_n),
        microfacet_warp("ggx", square_to_ggx, square_to_ggx_pdf, square_to_ggx_n),
        visible_warp("beckmann_visible", square_to_beckmann_visible, square_to_beckmann_visible_pdf, square_to_beckmann_visible_n),
        visible_warp("ggx_visible", square_to_ggx_visible, square_to_ggx_visible_pdf, square_to_ggx_visible_n),
        {"piecewise_2d_constant", [](const WarpArgs&) { return piecewise_case("constant"); }},
        {"piecewise_2d_zero_rows", [](const WarpArgs&) { return piecewise_case("zero_rows"); }},
        {"piecewise_2d_bright_texel", [](const WarpArgs&) { return piecewise_case("bright_texel"); }},
        {"piecewise_2d_1x1", [](const WarpArgs&) { return piecewise_case("1x1"); }},
        // The zoo (renderer/warps/zoo): each must be rejected.
        {"zoo/cosine_hemisphere_uniform_pdf", [](const WarpArgs&) {
             return spherical_warp(zoo::cosine_hemisphere_uniform_pdf, zoo::cosine_hemisphere_uniform_pdf_pdf);
         }},
        microfacet_warp("zoo/beckmann_pdf_missing_cos", zoo::beckmann_pdf_missing_cos, zoo::beckmann_pdf_missing_cos_pdf),
        {"zoo/uniform_disk_linear_radius", [](const WarpArgs&) {
             return planar_warp(zoo::uniform_disk_linear_radius, zoo::uniform_disk_linear_radius_pdf, stats::make_disk_domain());
         }},
        {"zoo/spherical_cap_disk_normalisation",
         [](const WarpArgs& a) {
             const float m = a.cos_theta_max;
             return spherical_warp([m](const Point2f& u) { return zoo::spherical_cap_disk_normalisation(u, m); },
                                   [m](const Vector3f& v) { return zoo::spherical_cap_disk_normalisation_pdf(v, m); });
         },
         false, true},
    };
    return defs;
}

std::string format_param(float v) { return fmt::format("{:g}", v); }

// A plugin's warp (renderer/warps/plugin_warp.h), binned on the domain it
// declares; hemispheres on the whole sphere, so that a sample below the
// horizon lands in a cell that expects nothing and fails the test.
WarpFunctions plugin_warp(const PluginWarpRef& ref, ParamList& params) {
    const auto warp = create_plugin_warp(ref, params.values());
    params.values().clear();
    const wb_domain domain = warp->domain();
    const bool planar = domain == WB_DOMAIN_SQUARE || domain == WB_DOMAIN_SYMMETRIC_SQUARE || domain == WB_DOMAIN_DISK;
    // Batched through the plugin's array entry points; planar points lie in z = 0.
    WarpFunctions w;
    w.sample = [warp, planar](size_t n, const Point2f* u, Vec3* out) {
        std::vector<Vector3f> points(n);
        warp->sample_n(n, u, points.data());
        for (size_t i = 0; i < n; ++i) {
            if (planar) points[i].z() = 0;
            out[i] = points[i].cast<double>();
        }
    };
    w.pdf = [warp, planar](size_t n, const Vec3* x, double* out) {
        std::vector<Vector3f> points(n);
        for (size_t i = 0; i < n; ++i) points[i] = planar ? Vector3f(float(x[i].x()), float(x[i].y()), 0) : x[i].cast<float>();
        std::vector<float> values(n);
        warp->pdf_n(n, points.data(), values.data());
        std::copy(values.begin(), values.end(), out);
    };
    switch (domain) {
        case WB_DOMAIN_SQUARE: w.domain = stats::make_square_domain(); break;
        case WB_DOMAIN_SYMMETRIC_SQUARE: w.domain = stats::make_symmetric_square_domain(); break;
        case WB_DOMAIN_DISK: w.domain = stats::make_disk_domain(); break;
        default: w.domain = stats::make_sphere_domain();
    }
    return w;
}

}  // namespace

warp::PiecewiseConstant2D piecewise_test_image(const std::string& name) {
    if (name == "1x1") return warp::PiecewiseConstant2D({2.5f}, 1, 1);
    std::vector<float> w(16, 1.0f);
    if (name == "zero_rows") {
        // Rows 0 (an edge) and 2 (between two others) hold nothing; the rest vary.
        for (int x = 0; x < 4; ++x) w[size_t(x)] = w[size_t(8 + x)] = 0.0f, w[size_t(4 + x)] = float(x + 1), w[size_t(12 + x)] = float(4 - x);
    } else if (name == "bright_texel") {
        w[size_t(1 * 4 + 2)] = 1e4f;  // 10^4 times the rest
    } else if (name != "constant") {
        throw InputError(fmt::format("unknown piecewise test image '{}': expected constant, zero_rows, bright_texel or 1x1", name));
    }
    return warp::PiecewiseConstant2D(std::move(w), 4, 4);
}

std::vector<std::string> warp_names() {
    std::vector<std::string> names;
    for (const auto& d : definitions()) names.push_back(d.name);
    return names;
}

WarpFunctions make_warp(const std::string& name, ParamList params, float theta_deg, float phi_deg) {
    const WarpDefinition* def = nullptr;
    for (const auto& d : definitions())
        if (d.name == name) def = &d;
    if (!def) {
        if (const auto plugin = find_plugin_warp(name)) {
            std::string label = "warp " + name;
            for (const auto& [key, text] : params.values()) label += fmt::format(" {}={}", key, text);
            WarpFunctions w = plugin_warp(*plugin, params);
            w.label = label;
            return w;
        }
        std::string known;
        for (const auto& n : warp_names()) known += (known.empty() ? "" : ", ") + n;
        for (const auto& lib : loaded_plugins())
            for (int i = 0; i < lib->table().warp_count; ++i) known += fmt::format(", {}", lib->table().warps[i].name);
        throw InputError(fmt::format("unknown warp '{}': expected one of {}", name, known));
    }
    WarpArgs a;
    std::string label = name;
    if (def->uses_alpha) {
        a.alpha = params.take_float("alpha", a.alpha);
        if (!(a.alpha > 0)) throw InputError("parameter alpha: expected a positive number");
        label += " alpha=" + format_param(a.alpha);
    }
    if (def->uses_cap) {
        a.cos_theta_max = params.take_float("cos_theta_max", a.cos_theta_max);
        if (!(a.cos_theta_max >= -1 && a.cos_theta_max < 1)) throw InputError("parameter cos_theta_max: expected [-1, 1)");
        label += " cos_theta_max=" + format_param(a.cos_theta_max);
    }
    if (def->uses_wi) {
        a.wi = spherical_direction(deg_to_rad(theta_deg), deg_to_rad(phi_deg));
        label += fmt::format(" theta={:g}", theta_deg);
    }
    params.require_all_used("warp " + name);
    WarpFunctions w = def->make(a);
    w.label = "warp " + label;
    return w;
}

Chi2Case make_warp_case(const WarpFunctions& w, uint64_t seed) {
    Chi2Case c;
    c.name = w.label;
    c.sample = [warp = w.sample](IndependentSampler& s, size_t n, stats::SampleColumns& out) {
        thread_local std::vector<Point2f> u;
        thread_local std::vector<Vec3> points;
        u.resize(n);
        points.resize(n);
        draw_variates(s, n, nullptr, u.data());
        warp(n, u.data(), points.data());
        for (size_t i = 0; i < n; ++i) out.set_point(i, points[i].x(), points[i].y(), points[i].z());
    };
    c.pdf = w.pdf;
    c.domain = w.domain;
    set_resolution(c, 20);
    if (w.lobe_at_pole) {
        c.domain = make_lobe_domain(c.sample, Vec3(0, 0, 1), Vec3(0, 0, -1), seed);
        set_resolution(c, 40);
    }
    return c;
}

Chi2Case make_warp_case(const std::string& name, ParamList params, float theta_deg, float phi_deg, uint64_t seed) {
    return make_warp_case(make_warp(name, std::move(params), theta_deg, phi_deg), seed);
}

std::vector<WarpConfiguration> warp_suite() {
    std::vector<WarpConfiguration> suite;
    for (const auto& d : definitions()) {
        if (d.name.rfind("zoo/", 0) == 0) {
            std::map<std::string, std::string> params;
            if (d.uses_alpha) params["alpha"] = "0.5";
            suite.push_back({d.name, params, 0, true});
        } else if (d.uses_cap) {
            for (const char* m : {"0.5", "-0.3", "0.99"}) suite.push_back({d.name, {{"cos_theta_max", m}}, 0});
        } else if (d.uses_alpha) {
            for (const char* alpha : {"0.001", "0.01", "0.1", "0.5", "1"})
                for (float theta : d.uses_wi ? std::vector<float>{0, 60, 89} : std::vector<float>{0})
                    suite.push_back({d.name, {{"alpha", alpha}}, theta});
        } else {
            suite.push_back({d.name, {}, 0});
        }
    }
    return suite;
}

}  // namespace wb::checks
