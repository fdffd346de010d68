#include "python/src/callbacks.h"

#include "renderer/core/log.h"
#include "validation/checks/sampler_signature.h"
#include "validation/checks/variates.h"

#include <fmt/format.h>

namespace wb::python {
namespace {

py::array_t<double> variates_array(const Point2f* u, size_t n) {
    py::array_t<double> a({py::ssize_t(n), py::ssize_t(2)});
    double* d = a.mutable_data();
    for (size_t i = 0; i < n; ++i) {
        d[2 * i] = u[i].x();
        d[2 * i + 1] = u[i].y();
    }
    return a;
}

py::array_t<double> values_array(const float* v, size_t n) {
    py::array_t<double> a{py::ssize_t(n)};
    std::copy(v, v + n, a.mutable_data());
    return a;
}

py::array_t<double> directions_array(const Vector3f* v, size_t n) {
    py::array_t<double> a({py::ssize_t(n), py::ssize_t(3)});
    double* d = a.mutable_data();
    for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) d[3 * i + k] = v[i][k];
    return a;
}

// A per-sample quantity returned as (n,) or as one row per sample (n, 3)
// (colours); a 1-D array is grey.
Color3f colour_row(const DoubleArray& a, py::ssize_t i) {
    const double* p = a.data();
    return a.ndim() == 1 ? Color3f::Constant(float(p[i])) : Color3f(float(p[3 * i]), float(p[3 * i + 1]), float(p[3 * i + 2]));
}

DoubleArray colours(const py::handle& value, const std::string& what, py::ssize_t n) {
    const DoubleArray a = as_doubles(value, what);
    if (a.ndim() == 1) return as_rows(a, what, 0, n);
    return as_rows(a, what, 3, n);
}

// A callable the engine's functions can share and drop from any thread:
// the last owner takes the GIL to release the Python reference.
std::shared_ptr<py::object> shared_callable(py::object f) {
    return std::shared_ptr<py::object>(new py::object(std::move(f)), [](py::object* o) {
        py::gil_scoped_acquire gil;
        delete o;
    });
}

std::vector<checks::CallableParameter> parameters_of(const py::object& f) {
    py::object signature;
    try {
        signature = py::module_::import("inspect").attr("signature")(f);
    } catch (const py::error_already_set&) {
        // Compiled callables (a warpbench.Warp's sample) may have none: one argument.
        return {checks::CallableParameter{}};
    }
    const py::object empty = py::module_::import("inspect").attr("Parameter").attr("empty");
    std::vector<checks::CallableParameter> parameters;
    for (const py::handle p : signature.attr("parameters").attr("values")()) {
        const std::string kind = py::str(p.attr("kind").attr("name"));
        parameters.push_back({kind == "POSITIONAL_ONLY" || kind == "POSITIONAL_OR_KEYWORD", p.attr("default").ptr() != empty.ptr()});
    }
    return parameters;
}

}  // namespace

stats::SampleBatchFunction sample_batch(py::object sample, int dims) {
    const std::vector<checks::CallableParameter> parameters = parameters_of(sample);
    const checks::SamplerForm form = checks::sampler_form(parameters);
    const bool with_lobe = form == checks::SamplerForm::ULobeU;
    int required = 0;
    for (const auto& p : parameters) required += p.positional && !p.has_default;
    const std::string assumed = checks::describe_assumed(form, required);
    auto callable = shared_callable(std::move(sample));
    return [callable, with_lobe, dims, assumed](IndependentSampler& sampler, size_t n, stats::SampleColumns& out) {
        if (n == 0) return;
        std::vector<float> u_lobe(with_lobe ? n : 0);
        std::vector<Point2f> u(n);
        checks::draw_variates(sampler, n, with_lobe ? u_lobe.data() : nullptr, u.data());
        py::gil_scoped_acquire gil;
        py::object result;
        try {
            result = with_lobe ? (*callable)(values_array(u_lobe.data(), n), variates_array(u.data(), n))
                               : (*callable)(variates_array(u.data(), n));
        } catch (py::error_already_set& e) {
            // The exception keeps its type (a test's `except` still works); its note says how it was called.
            if (py::hasattr(e.value(), "add_note")) e.value().attr("add_note")(assumed);
            throw;
        }
        const bool with_weights = py::isinstance<py::tuple>(result);
        if (with_weights && py::len(result) != 2)
            throw InputError("sample: expected points, or a tuple (points, weights)");
        const DoubleArray points = as_rows(with_weights ? result[py::int_(0)] : result, "sample() points", dims, py::ssize_t(n));
        const std::optional<DoubleArray> weights =
            with_weights ? std::optional(as_rows(result[py::int_(1)], "sample() weights", 0, py::ssize_t(n))) : std::nullopt;
        for (size_t i = 0; i < n; ++i) {
            const double w = weights ? weights->data()[i] : 1.0;
            if (w == 0) {
                out.set_absorbed(i);
                continue;
            }
            stats::Vec3 p = stats::Vec3::Zero();
            for (int k = 0; k < dims; ++k) p[k] = points.data()[dims * i + k];
            out.set(i, stats::Sample{p, w});
        }
    };
}

stats::PdfBatchFunction pdf_batch(py::object pdf, int dims) {
    auto callable = shared_callable(std::move(pdf));
    return [callable, dims](size_t n, const stats::Vec3* points, double* out) {
        if (n == 0) return;
        py::gil_scoped_acquire gil;
        py::array_t<double> x({py::ssize_t(n), py::ssize_t(dims)});
        double* d = x.mutable_data();
        for (size_t i = 0; i < n; ++i)
            for (int k = 0; k < dims; ++k) d[dims * i + k] = points[i][k];
        const DoubleArray values = as_rows((*callable)(x), "pdf()", 0, py::ssize_t(n));
        std::copy(values.data(), values.data() + n, out);
    };
}

checks::BsdfCallbacks bsdf_callbacks(py::object sample, py::object eval, py::object pdf) {
    auto s = shared_callable(std::move(sample));
    auto e = shared_callable(std::move(eval));
    auto p = shared_callable(std::move(pdf));
    checks::BsdfCallbacks c;
    c.sample = [s](checks::SampleBatch& b) {
        py::gil_scoped_acquire gil;
        const py::ssize_t n = py::ssize_t(b.n);
        const py::object result = (*s)(directions_array(b.wi, b.n), values_array(b.u_lobe, b.n), variates_array(b.u, b.n));
        if (!py::isinstance<py::tuple>(result) || py::len(result) < 3 || py::len(result) > 5)
            throw InputError("sample: expected a tuple (wo, weight, pdf[, eta[, component]])");
        const py::tuple t = result.cast<py::tuple>();
        const DoubleArray wo = as_rows(t[0], "sample() wo", 3, n), weight = colours(t[1], "sample() weight", n),
                          pdf = as_rows(t[2], "sample() pdf", 0, n);
        const bool has_eta = t.size() > 3 && !t[3].is_none(), has_component = t.size() > 4 && !t[4].is_none();
        const std::optional<DoubleArray> eta = has_eta ? std::optional(as_rows(t[3], "sample() eta", 0, n)) : std::nullopt;
        const std::optional<DoubleArray> component =
            has_component ? std::optional(as_rows(t[4], "sample() component", 0, n)) : std::nullopt;
        for (py::ssize_t i = 0; i < n; ++i) {
            b.wo[i] = row3f(wo, i);
            b.weight[i] = colour_row(weight, i);
            b.pdf[i] = float(pdf.data()[i]);
            if (eta) b.eta[i] = float(eta->data()[i]);
            if (component) b.component[i] = int(component->data()[i]);
        }
    };
    c.eval = [e](size_t n, const Vector3f* wi, const Vector3f* wo, Color3f* out) {
        py::gil_scoped_acquire gil;
        const DoubleArray f = colours((*e)(directions_array(wi, n), directions_array(wo, n)), "eval()", py::ssize_t(n));
        for (size_t i = 0; i < n; ++i) out[i] = colour_row(f, py::ssize_t(i));
    };
    c.pdf = [p](size_t n, const Vector3f* wi, const Vector3f* wo, float* out) {
        py::gil_scoped_acquire gil;
        const DoubleArray v = as_rows((*p)(directions_array(wi, n), directions_array(wo, n)), "pdf()", 0, py::ssize_t(n));
        for (size_t i = 0; i < n; ++i) out[i] = float(v.data()[i]);
    };
    return c;
}

checks::PhaseCallbacks phase_callbacks(py::object sample, py::object pdf, py::object eval) {
    auto s = shared_callable(std::move(sample));
    auto density = [](py::object f, const char* what) -> checks::PhaseCallbacks::Density {
        auto callable = shared_callable(std::move(f));
        return [callable, what](size_t n, const Vector3f* wi, const Vector3f* wo, float* out) {
            py::gil_scoped_acquire gil;
            const DoubleArray v = as_rows((*callable)(directions_array(wi, n), directions_array(wo, n)), what, 0,
                                          py::ssize_t(n));
            for (size_t i = 0; i < n; ++i) out[i] = float(v.data()[i]);
        };
    };
    checks::PhaseCallbacks c;
    c.sample = [s](checks::PhaseSampleBatch& b) {
        py::gil_scoped_acquire gil;
        const py::ssize_t n = py::ssize_t(b.n);
        const py::object result = (*s)(directions_array(b.wi, b.n), variates_array(b.u, b.n));
        const bool with_weight_and_pdf = py::isinstance<py::tuple>(result);
        if (with_weight_and_pdf && py::len(result) != 3)
            throw InputError("sample: expected wo (n, 3), or a tuple (wo, weight, pdf)");
        const DoubleArray wo = as_rows(with_weight_and_pdf ? result[py::int_(0)] : result, "sample() wo", 3, n);
        for (py::ssize_t i = 0; i < n; ++i) b.wo[i] = row3f(wo, i);
        b.has_weight_and_pdf = with_weight_and_pdf;
        if (!with_weight_and_pdf) return;
        const DoubleArray weight = as_rows(result[py::int_(1)], "sample() weight", 0, n),
                          pdf = as_rows(result[py::int_(2)], "sample() pdf", 0, n);
        for (py::ssize_t i = 0; i < n; ++i) {
            b.weight[i] = float(weight.data()[i]);
            b.pdf[i] = float(pdf.data()[i]);
        }
    };
    c.pdf = density(std::move(pdf), "pdf()");
    if (!eval.is_none()) c.eval = density(std::move(eval), "eval()");
    return c;
}

checks::EmitterCallbacks emitter_callbacks(py::object sample, py::object pdf, py::object eval) {
    auto s = shared_callable(std::move(sample));
    auto p = shared_callable(std::move(pdf));
    auto e = shared_callable(std::move(eval));
    checks::EmitterCallbacks c;
    c.sample = [s](checks::EmitterSampleBatch& b) {
        py::gil_scoped_acquire gil;
        const py::ssize_t n = py::ssize_t(b.n);
        const py::object result = (*s)(directions_array(b.ref, b.n), variates_array(b.u, b.n));
        if (!py::isinstance<py::tuple>(result) || py::len(result) != 4)
            throw InputError("sample: expected a tuple (wi, weight, pdf, distance)");
        const py::tuple t = result.cast<py::tuple>();
        const DoubleArray wi = as_rows(t[0], "sample() wi", 3, n), weight = colours(t[1], "sample() weight", n),
                          pdf = as_rows(t[2], "sample() pdf", 0, n), distance = as_rows(t[3], "sample() distance", 0, n);
        for (py::ssize_t i = 0; i < n; ++i) {
            b.wi[i] = row3f(wi, i);
            b.weight[i] = colour_row(weight, i);
            b.pdf[i] = float(pdf.data()[i]);
            b.distance[i] = float(distance.data()[i]);
        }
    };
    c.pdf = [p](size_t n, const Point3f* ref, const Vector3f* wi, float* out) {
        py::gil_scoped_acquire gil;
        const DoubleArray v = as_rows((*p)(directions_array(ref, n), directions_array(wi, n)), "pdf()", 0, py::ssize_t(n));
        for (size_t i = 0; i < n; ++i) out[i] = float(v.data()[i]);
    };
    c.eval = [e](size_t n, const Point3f* ref, const Vector3f* wi, Color3f* out) {
        py::gil_scoped_acquire gil;
        const DoubleArray L = colours((*e)(directions_array(ref, n), directions_array(wi, n)), "eval()", py::ssize_t(n));
        for (size_t i = 0; i < n; ++i) out[i] = colour_row(L, py::ssize_t(i));
    };
    return c;
}

}  // namespace wb::python
