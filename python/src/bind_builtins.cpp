// warp() and bsdf(): the built-in warps and BSDFs (and the zoo) with
// vectorised sample / eval / pdf, to compare a Python prototype with them.
#include "python/src/arrays.h"
#include "python/src/bindings.h"

#include "validation/checks/bsdf_checks.h"
#include "validation/checks/warp_checks.h"

#include <pybind11/stl.h>

namespace wb::python {
namespace {

using namespace pybind11::literals;

// Keyword arguments as the key=value text the catalogue reads (true/false for bools).
std::vector<std::pair<std::string, std::string>> params_of(const py::kwargs& kwargs) {
    std::vector<std::pair<std::string, std::string>> params;
    for (const auto& [key, value] : kwargs) {
        std::string text = py::isinstance<py::bool_>(value) ? (value.cast<bool>() ? "true" : "false")
                                                             : std::string(py::str(value));
        params.emplace_back(py::str(key), std::move(text));
    }
    return params;
}

struct PyWarp {
    checks::WarpFunctions warp;

    bool planar() const { return !warp.domain->spherical(); }
    py::ssize_t dims() const { return planar() ? 2 : 3; }

    py::array_t<double> sample(const py::handle& u_arg) const {
        const DoubleArray u = as_rows(u_arg, "u", 2);
        const py::ssize_t n = u.shape(0), d = dims();
        std::vector<Point2f> variates(n);
        for (py::ssize_t i = 0; i < n; ++i) variates[i] = Point2f(float(u.data()[2 * i]), float(u.data()[2 * i + 1]));
        std::vector<stats::Vec3> points(n);
        warp.sample(size_t(n), variates.data(), points.data());
        py::array_t<double> out = empty_rows(n, d);
        for (py::ssize_t i = 0; i < n; ++i)
            for (py::ssize_t k = 0; k < d; ++k) out.mutable_data()[d * i + k] = points[i][k];
        return out;
    }

    py::array_t<double> pdf(const py::handle& x_arg) const {
        const DoubleArray x = as_rows(x_arg, "x", dims());
        const py::ssize_t n = x.shape(0), d = dims();
        std::vector<stats::Vec3> points(n, stats::Vec3::Zero());
        for (py::ssize_t i = 0; i < n; ++i)
            for (py::ssize_t k = 0; k < d; ++k) points[i][k] = x.data()[d * i + k];
        py::array_t<double> out{n};
        warp.pdf(size_t(n), points.data(), out.mutable_data());
        return out;
    }
};

struct PyBSDF {
    checks::BsdfSetup setup;

    // wi as (n, 3) rows for n queries: one direction (3,) is used for all.
    static DoubleArray directions(const py::handle& wi, py::ssize_t n) { return as_rows(wi, "wi", 3, n, n); }

    py::tuple sample(const py::handle& wi_arg, const py::handle& u_lobe_arg, const py::handle& u_arg) const {
        const DoubleArray u_lobe = as_rows(u_lobe_arg, "u_lobe", 0);
        const py::ssize_t n = u_lobe.shape(0);
        const DoubleArray u = as_rows(u_arg, "u", 2, n), wi = directions(wi_arg, n);
        std::vector<BSDFQuery> recs(n);
        std::vector<float> lobe_variates(n);
        std::vector<Point2f> variates(n);
        for (py::ssize_t i = 0; i < n; ++i) {
            recs[i] = BSDFQuery(row3f(wi, i));
            lobe_variates[i] = float(u_lobe.data()[i]);
            variates[i] = Point2f(float(u.data()[2 * i]), float(u.data()[2 * i + 1]));
        }
        std::vector<BSDFSample> samples(n);
        setup.bsdf->sample_n(size_t(n), recs.data(), lobe_variates.data(), variates.data(), samples.data());
        py::array_t<double> wo = empty_rows(n, 3), weight = empty_rows(n, 3), pdf{n};
        for (py::ssize_t i = 0; i < n; ++i) {
            for (int k = 0; k < 3; ++k) {
                wo.mutable_data()[3 * i + k] = recs[i].wo[k];
                weight.mutable_data()[3 * i + k] = samples[i].weight[k];
            }
            pdf.mutable_data()[i] = samples[i].pdf;
        }
        return py::make_tuple(wo, weight, pdf);
    }

    // (wi, wo) rows as solid-angle queries.
    static std::vector<BSDFQuery> queries(const py::handle& wi_arg, const py::handle& wo_arg) {
        const DoubleArray wo = as_rows(wo_arg, "wo", 3);
        const py::ssize_t n = wo.shape(0);
        const DoubleArray wi = directions(wi_arg, n);
        std::vector<BSDFQuery> recs;
        recs.reserve(n);
        for (py::ssize_t i = 0; i < n; ++i) recs.emplace_back(row3f(wi, i), row3f(wo, i));
        return recs;
    }

    py::array_t<double> eval(const py::handle& wi_arg, const py::handle& wo_arg) const {
        const std::vector<BSDFQuery> recs = queries(wi_arg, wo_arg);
        std::vector<Color3f> f(recs.size());
        setup.bsdf->eval_n(recs.size(), recs.data(), f.data());
        py::array_t<double> out = empty_rows(py::ssize_t(recs.size()), 3);
        for (size_t i = 0; i < recs.size(); ++i)
            for (int k = 0; k < 3; ++k) out.mutable_data()[3 * i + k] = f[i][k];
        return out;
    }

    py::array_t<double> pdf(const py::handle& wi_arg, const py::handle& wo_arg) const {
        const std::vector<BSDFQuery> recs = queries(wi_arg, wo_arg);
        std::vector<float> p(recs.size());
        setup.bsdf->pdf_n(recs.size(), recs.data(), p.data());
        py::array_t<double> out{py::ssize_t(recs.size())};
        std::copy(p.begin(), p.end(), out.mutable_data());
        return out;
    }
};

}  // namespace

void bind_builtins(py::module_& m) {
    py::class_<PyWarp>(m, "Warp", "A built-in warp (renderer/warps): vectorised sample and pdf.")
        .def_property_readonly("name", [](const PyWarp& w) { return w.warp.label; }, "e.g. 'warp ggx alpha=0.1'")
        .def_property_readonly("domain", [](const PyWarp& w) { return w.warp.domain->name(); },
                               "the domain its chi2 test bins on (a name chi2() accepts)")
        .def_property_readonly("planar", &PyWarp::planar, "True when points are 2D, False for unit directions")
        .def("sample", &PyWarp::sample, "u"_a,
             "Points (n, 2) or unit directions (n, 3) for the variates u, an (n, 2) array in [0, 1)^2.")
        .def("pdf", &PyWarp::pdf, "x"_a, "Density (n,) at points (n, 2) or directions (n, 3): area or solid angle.");
    m.def(
        "warp",
        [](const std::string& name, float theta, float phi, const py::kwargs& kwargs) {
            const auto params = params_of(kwargs);
            return PyWarp{checks::make_warp(name, checks::ParamList({params.begin(), params.end()}), theta, phi)};
        },
        "name"_a, "theta"_a = 0.0f, "phi"_a = 0.0f, R"(A built-in warp by the name `warpbench chi2 --warp` takes.

warpbench.warp("cosine_hemisphere"), warp("ggx", alpha=0.1), warp("ggx_visible",
alpha=0.3, theta=60) (theta, phi in degrees give wi of the visible-normal
warps), warp("uniform_spherical_cap", cos_theta_max=0.5); the zoo as
"zoo/<name>". Raises InputError for unknown names or parameters.)");

    py::class_<PyBSDF>(m, "BSDF", R"(A built-in BSDF (renderer/bsdfs) with vectorised sample, eval and pdf.

Conventions of docs/bsdfs.md: local frame with the normal +z, wi and wo
pointing away from the surface, eval without the cosine, sample weight =
eval * |cos theta_o| / pdf. wi is one direction (3,) or one per query (n, 3).)")
        .def_property_readonly("name", [](const PyBSDF& b) { return b.setup.label(); })
        .def_property_readonly("transmissive", [](const PyBSDF& b) { return b.setup.bsdf->has_transmission(); })
        .def_property_readonly("delta", [](const PyBSDF& b) { return b.setup.bsdf->is_delta(); })
        .def_property_readonly("alpha", [](const PyBSDF& b) { return b.setup.alpha; }, "roughness (1 without one)")
        .def_property_readonly("int_ior", [](const PyBSDF& b) { return b.setup.int_ior; })
        .def_property_readonly("ext_ior", [](const PyBSDF& b) { return b.setup.ext_ior; })
        .def("sample", &PyBSDF::sample, "wi"_a, "u_lobe"_a, "u"_a,
             "(wo (n, 3), weight (n, 3), pdf (n,)) for variates u_lobe (n,) and u (n, 2); pdf 0 where sampling failed.")
        .def("eval", &PyBSDF::eval, "wi"_a, "wo"_a, "f(wi, wo) (n, 3), without the cosine.")
        .def("pdf", &PyBSDF::pdf, "wi"_a, "wo"_a, "Solid-angle density (n,) of sampling wo given wi.");
    m.def(
        "bsdf", [](const std::string& type, const py::kwargs& kwargs) { return PyBSDF{checks::make_bsdf_setup(type, params_of(kwargs))}; },
        "type"_a, R"(A built-in BSDF by its catalogue name and parameters (docs/bsdfs.md).

warpbench.bsdf("roughdielectric", alpha=0.1, int_ior=1.5), bsdf("diffuse"),
bsdf("roughconductor", distribution="ggx", alpha=0.3, sample_visible=False);
the zoo as "zoo/<name>". Raises InputError for unknown types or parameters.)");
}

}  // namespace wb::python
