// read_exr, write_exr, compare, render.
#include "python/src/arrays.h"
#include "python/src/bindings.h"

#include "renderer/core/log.h"
#include "renderer/image/exr.h"
#include "renderer/integrators/integrator.h"
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"
#include "validation/compare/comparison.h"
#include "validation/compare/image_pair.h"
#include "validation/compare/verdict.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <optional>

namespace wb::python {
namespace {

using namespace pybind11::literals;

py::dict attributes_dict(const RenderAttributes& a) {
    py::dict d;
    if (a.spp) d["spp"] = *a.spp;
    if (a.seconds) d["seconds"] = *a.seconds;
    if (a.seed) d["seed"] = *a.seed;
    if (a.integrator) d["integrator"] = *a.integrator;
    if (a.partial) d["partial"] = *a.partial;
    return d;
}

RenderAttributes attributes_of(const py::dict& d) {
    RenderAttributes a;
    for (const auto& [key, value] : d) {
        const std::string k = py::str(key);
        if (k == "spp") a.spp = value.cast<int>();
        else if (k == "seconds") a.seconds = value.cast<float>();
        else if (k == "seed") a.seed = value.cast<uint64_t>();
        else if (k == "integrator") a.integrator = value.cast<std::string>();
        else if (k == "partial") a.partial = value.cast<bool>();
        else throw InputError(fmt::format("attributes: unknown attribute '{}': expected spp, seconds, seed, integrator, partial", k));
    }
    return a;
}

py::dict read_exr_dict(const std::string& path) {
    const ExrFile file = read_exr(path);
    const Image& image = file.image;
    py::dict out, channels;
    for (const std::string& name : image.channels()) channels[py::str(name)] = channels_array(image, {name});
    if (image.has_channels(RgbChannels)) out["color"] = channels_array(image, RgbChannels);
    if (image.has_channels(VarianceChannels)) out["variance"] = channels_array(image, VarianceChannels);
    if (image.has_channels({EffectiveSampleCountChannel}))
        out["n_eff"] = channels_array(image, {EffectiveSampleCountChannel});
    out["channels"] = channels;
    out["attributes"] = attributes_dict(file.attributes);
    return out;
}

void write_exr_file(const std::string& path, const py::handle& color, const py::handle& variance,
                    const py::handle& n_eff, const py::dict& attributes) {
    const Image rgb = rgb_image(color, "color");
    std::vector<std::string> names = RgbChannels;
    if (!variance.is_none()) names.insert(names.end(), VarianceChannels.begin(), VarianceChannels.end());
    if (!n_eff.is_none()) names.push_back(EffectiveSampleCountChannel);
    Image image(rgb.width(), rgb.height(), names);
    set_channels(image, color, 0, 3, "color");
    if (!variance.is_none()) set_channels(image, variance, 3, 3, "variance");
    if (!n_eff.is_none()) set_channels(image, n_eff, int(names.size()) - 1, 1, "n_eff");
    const RenderAttributes a = attributes_of(attributes);
    py::gil_scoped_release release;
    write_exr(path, image, a);
}

// An image argument of compare(): a path (its variance channels come
// along, or from `variance` when that is a path too) or an (h, w, 3) array
// (with `variance` an (h, w, 3) array of the variance of each pixel's mean).
Image comparison_image(const py::handle& value, const py::handle& variance, const std::string& what) {
    if (py::isinstance<py::str>(value)) {
        const std::string variance_path = variance.is_none() ? "" : variance.cast<std::string>();
        return compare::read_with_variance(value.cast<std::string>(), variance_path);
    }
    const Image color = rgb_image(value, what);
    if (variance.is_none()) return color;
    return compare::with_variance(color, rgb_image(variance, what + "_variance"), what + "_variance");
}

py::dict compare_images(const py::handle& test, const py::handle& reference, const py::handle& test_variance,
                        const py::handle& reference_variance, const std::optional<std::string>& metric,
                        std::optional<double> fail, std::optional<double> warn) {
    const Image t = comparison_image(test, test_variance, "test");
    const Image r = comparison_image(reference, reference_variance, "reference");
    const compare::VerdictOptions options{metric.value_or(""), fail, warn};
    std::optional<compare::ImagePair> images;
    compare::Comparison c;
    std::string deciding;
    {
        py::gil_scoped_release release;
        images.emplace(t, r);
        deciding = compare::deciding_metric(*images, options);
        c = compare::compare(*images);
    }
    const compare::Verdict verdict = compare::judge(c, deciding, options);
    const compare::ImageMetrics& m = c.metrics;
    py::dict metrics("relmse"_a = m.relmse, "mse"_a = m.mse, "mae"_a = m.mae, "max_abs_error"_a = m.max_abs_error,
                     "max_error_pixel"_a = py::make_tuple(m.max_error_x, m.max_error_y),
                     "mean_luminance_test"_a = m.mean_luminance_test,
                     "mean_luminance_reference"_a = m.mean_luminance_reference, "nonfinite"_a = m.nonfinite);
    if (m.relmse_without_reference_noise) metrics["relmse_without_reference_noise"] = *m.relmse_without_reference_noise;
    const compare::ZTestResult& z = c.z_test;
    py::dict z_test("passed"_a = z.passed, "pass_fraction"_a = z.pass_fraction, "pixel_channels"_a = z.pixel_channels,
                    "rejected"_a = z.rejected, "nonfinite"_a = z.nonfinite, "significance"_a = z.significance,
                    "min_p_value"_a = z.min_p_value, "reason"_a = z.reason);
    return py::dict("verdict"_a = compare::to_string(verdict), "passed"_a = verdict != compare::Verdict::Failure,
                    "metric"_a = deciding, "pass_fraction"_a = z.pass_fraction, "metrics"_a = metrics,
                    "z_test"_a = z_test);
}

py::tuple render_scene(const std::string& path, std::optional<uint32_t> spp, std::optional<uint64_t> seed,
                       const std::optional<std::string>& integrator, const SceneDefines& defines, int threads) {
    RenderResult result;
    {
        py::gil_scoped_release release;
        std::unique_ptr<Scene> scene = load_scene(path, defines);
        if (integrator) scene->set_integrator(create_integrator(*integrator));
        RenderOptions options;
        options.spp = spp.value_or(scene->settings().spp);
        options.seed = seed.value_or(scene->settings().seed);
        options.threads = threads;
        options.with_variance = true;
        result = render(*scene, options);
    }
    return py::make_tuple(channels_array(result.image, RgbChannels), channels_array(result.image, VarianceChannels));
}

}  // namespace

void bind_images(py::module_& m) {
    m.def("read_exr", &read_exr_dict, "path"_a, R"(Reads an OpenEXR file.

Returns a dict: "channels" maps every channel name to an (h, w) float32
array; "color" (h, w, 3) when the file has R, G, B; "variance" (h, w, 3), the
variance of each pixel's mean, when it has variance.R/G/B; "n_eff" (h, w),
the effective sample count, when it has that channel; "attributes", the
header attributes a render writes (spp, seconds, seed, integrator, partial).
Raises InputError for a missing, unreadable or corrupt file.)");
    m.def("write_exr", &write_exr_file, "path"_a, "color"_a, "variance"_a = py::none(), "n_eff"_a = py::none(),
          "attributes"_a = py::dict(), R"(Writes an OpenEXR file (32-bit float) atomically (temporary file, then rename).

color: (h, w, 3); variance: (h, w, 3), written as variance.R/G/B; n_eff:
(h, w); attributes: a dict with any of spp, seconds, seed, integrator,
partial. Raises InputError for wrong shapes, unknown attributes or an
unwritable path.)");
    m.def("compare", &compare_images, "test"_a, "reference"_a, "test_variance"_a = py::none(),
          "reference_variance"_a = py::none(), "metric"_a = py::none(), "fail"_a = py::none(), "warn"_a = py::none(),
          R"(Compares a test image with a reference: the verdict of `warpbench diff`.

test, reference: EXR paths (variance channels are read from the file, or
from test_variance / reference_variance when those are paths too) or
(h, w, 3) arrays (with optional (h, w, 3) arrays of the variance of each
pixel's mean). metric: "z" (the two-sample z-test; the default when either
image has variance), "relmse" (the default otherwise), "mse" or "mae";
fail / warn: thresholds of the threshold metrics (fail defaults to 1e-3).

Returns a dict: verdict ("PASS", "WARNING", "FAILURE", as diff prints and
exits 0, 1, 2), passed (verdict is not FAILURE), metric (the one that
decided), pass_fraction (of the z-test's pixel-channels), metrics (relmse,
mse, mae, max_abs_error, max_error_pixel, mean luminances, nonfinite,
relmse_without_reference_noise when the reference has variance) and z_test
(passed, pass_fraction, rejected, significance, min_p_value, reason).
Raises InputError when the sizes differ or a file cannot be read.)");
    m.def("render", &render_scene, "scene"_a, "spp"_a = py::none(), "seed"_a = py::none(), "integrator"_a = py::none(),
          "defines"_a = SceneDefines{}, "threads"_a = 0, R"(Renders a scene file (Mitsuba 3 or Nori XML).

spp and seed default to the scene's; integrator replaces the scene's (a
name create_integrator knows, e.g. "path"); defines sets Mitsuba's $name
defaults; threads 0 uses every hardware thread (the image does not depend
on it). Returns (image, variance), both (h, w, 3) float32: the pixel means
and the variance of each mean. Raises InputError for a bad scene.)");
}

}  // namespace wb::python
