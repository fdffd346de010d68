// Cameras from scene nodes: the sensor's own properties, its film
// (resolution, reconstruction filter) and Mitsuba's defaults.
#include "renderer/render/camera.h"

#include "renderer/render/perspective.h"

namespace wb {
namespace {

constexpr int64_t MaxResolution = 16384;

FovAxis parse_fov_axis(const SceneNode& node) {
    const std::string axis = node.props.get_string("fov_axis", "x");
    static const std::pair<const char*, FovAxis> axes[] = {{"x", FovAxis::X},
                                                           {"y", FovAxis::Y},
                                                           {"diagonal", FovAxis::Diagonal},
                                                           {"smaller", FovAxis::Smaller},
                                                           {"larger", FovAxis::Larger}};
    for (const auto& [name, value] : axes)
        if (axis == name) return value;
    node.props.fail("fov_axis", fmt::format("unknown fov_axis '{}': expected x, y, diagonal, smaller or larger", axis));
}

// A Mitsuba parameter Warpbench does not implement is accepted only at the
// value that makes it a no-op (Mitsuba's default); any other value is an
// error, never silently ignored.
void require_float(const Properties& props, const char* name, float expected, const char* feature) {
    if (!props.has(name)) return;
    const float v = props.get_float(name);
    if (v != expected)
        props.fail(name, fmt::format("{} = {} is not supported ({} is not implemented): only {}", name, v, feature,
                                     expected));
}

// Mitsuba's focal_length: a string such as "50mm" (the unit may be left out)
// or a number of millimetres; default 50 mm.
double read_focal_length(const SceneNode& node) {
    if (!node.props.has("focal_length")) return 50.0;
    std::string text;
    try {
        text = node.props.get_string("focal_length");
    } catch (const InputError&) {
        text = fmt::format("{}", node.props.get_float("focal_length"));
    }
    std::string number = text;
    if (number.size() > 2 && number.compare(number.size() - 2, 2, "mm") == 0) number.resize(number.size() - 2);
    char* end = nullptr;
    const double mm = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size() || !std::isfinite(mm) || !(mm > 0.0))
        node.props.fail("focal_length",
                        fmt::format("focal_length '{}' is invalid: expected a positive length in mm such as \"50mm\"", text));
    return mm;
}

int64_t read_resolution_side(const SceneNode& film, const char* name, int64_t def) {
    const int64_t v = film.props.get_int(name, def);
    if (v < 1 || v > MaxResolution)
        film.props.fail(name, fmt::format("film {} {} is invalid: expected 1 to {} pixels", name, v, MaxResolution));
    return v;
}

// Film resolution (Mitsuba's hdrfilm defaults to 768 x 576) and filter.
Vector2i read_film(const SceneNode& sensor, std::unique_ptr<ReconstructionFilter>& filter) {
    const auto films = sensor.children_of("film");
    if (films.size() > 1) films[1]->fail("a sensor takes at most one film");
    filter = create_default_filter();
    if (films.empty()) return {768, 576};
    const SceneNode& film = *films[0];
    if (film.type != "hdrfilm") film.fail(fmt::format("unknown film type '{}': expected hdrfilm", film.type));
    const int64_t width = read_resolution_side(film, "width", 768), height = read_resolution_side(film, "height", 576);
    if (width * height > MaxResolution * MaxResolution)
        film.fail(fmt::format("film resolution {} x {} is too large: expected at most {} pixels", width, height,
                              MaxResolution * MaxResolution));
    // Crops, and output formats other than RGB, are not implemented.
    require_float(film.props, "crop_offset_x", 0.0f, "film cropping");
    require_float(film.props, "crop_offset_y", 0.0f, "film cropping");
    require_float(film.props, "crop_width", static_cast<float>(width), "film cropping");
    require_float(film.props, "crop_height", static_cast<float>(height), "film cropping");
    if (film.props.has("pixel_format") && film.props.get_string("pixel_format") != "rgb")
        film.props.fail("pixel_format", fmt::format("pixel_format '{}' is not supported: only 'rgb'",
                                                    film.props.get_string("pixel_format")));
    // Output details that do not change the rendered values: OpenEXR is
    // written with float32 channels, so Mitsuba's default float16 and float32
    // are both accepted; other formats are refused.
    if (film.props.has("file_format")) {
        const std::string format = film.props.get_string("file_format");
        if (format != "openexr" && format != "exr")
            film.props.fail("file_format", fmt::format("file_format '{}' is not supported: only 'openexr'", format));
    }
    if (film.props.has("component_format")) {
        const std::string format = film.props.get_string("component_format");
        if (format != "float16" && format != "float32")
            film.props.fail("component_format", fmt::format("component_format '{}' is not supported: only float16 "
                                                            "or float32 (written as float32)", format));
    }
    if (film.props.get_bool("sample_border", false))
        film.props.fail("sample_border", "sample_border = true is not supported (samples are taken inside the film)");
    const auto filters = film.children_of("rfilter");
    if (filters.size() > 1) filters[1]->fail("a film takes at most one rfilter");
    if (!filters.empty()) filter = create_filter(*filters[0]);
    return {static_cast<int>(width), static_cast<int>(height)};
}

std::unique_ptr<Camera> create_perspective(const SceneNode& node) {
    PerspectiveParameters params;
    std::unique_ptr<ReconstructionFilter> filter;
    params.resolution = read_film(node, filter);
    const float aspect = static_cast<float>(params.resolution.x()) / static_cast<float>(params.resolution.y());

    // Without fov, Mitsuba 3 derives it from focal_length (default "50mm") on
    // a full-frame 36 x 24 mm film, measured along the film's DIAGONAL
    // (Mitsuba 3's sensor.h, parse_fov):
    //   fov_diagonal = 2 atan(sqrt(36^2 + 24^2) / (2 focal_length)) = 46.7930 deg for 50 mm,
    // so the horizontal fov depends on the image's aspect ratio a = width / height:
    //   tan(fov_x / 2) = tan(fov_diagonal / 2) / sqrt(1 + 1 / a^2),
    // e.g. 38.1848 deg for 768 x 576 and 34.0221 deg for a square image. fov_axis
    // then does not apply, and Mitsuba refuses it (an unreferenced property).
    float fov = 0.0f;
    FovAxis axis = FovAxis::X;
    if (node.props.has("fov")) {
        if (node.props.has("focal_length"))
            node.props.fail("focal_length", "give either fov or focal_length, not both (as Mitsuba 3 requires)");
        fov = node.props.get_float("fov");
        if (!(fov > 0.0f && fov < 180.0f))
            node.props.fail("fov", fmt::format("fov {} is invalid: expected degrees strictly between 0 and 180", fov));
        axis = parse_fov_axis(node);
    } else {
        if (node.props.has("fov_axis")) {
            parse_fov_axis(node);  // an unknown axis is reported as such first
            node.props.fail("fov_axis", "fov_axis without fov: Mitsuba 3 measures the default field of view (from "
                                        "focal_length) along the film diagonal and refuses fov_axis here");
        }
        const double focal_mm = read_focal_length(node);
        // In double, rounded once to float: the float of "46.793003", which
        // tests/data/mitsuba-defaults.json gives for Mitsuba's default.
        fov = static_cast<float>(2.0 * std::atan(std::sqrt(36.0 * 36.0 + 24.0 * 24.0) / (2.0 * focal_mm)) * 180.0 / M_PI);
        axis = FovAxis::Diagonal;
    }
    params.fov_x_degrees = horizontal_fov(fov, axis, aspect);
    if (!(params.fov_x_degrees > 0.0f && params.fov_x_degrees < 180.0f))
        node.props.fail("fov", fmt::format("fov {} along fov_axis gives a horizontal fov of {} degrees: expected less "
                                           "than 180", fov, params.fov_x_degrees));

    params.near_clip = node.props.get_float("near_clip", 1e-2f);
    params.far_clip = node.props.get_float("far_clip", 1e4f);
    if (!(params.near_clip > 0.0f) || !std::isfinite(params.near_clip))
        node.props.fail("near_clip", fmt::format("near_clip {} is invalid: expected a positive number", params.near_clip));
    if (!(params.far_clip > params.near_clip))
        node.props.fail("far_clip", fmt::format("far_clip {} is invalid: expected a number above near_clip {}",
                                                params.far_clip, params.near_clip));
    require_float(node.props, "principal_point_offset_x", 0.0f, "an off-centre principal point");
    require_float(node.props, "principal_point_offset_y", 0.0f, "an off-centre principal point");
    if (node.props.has("shutter_close") || node.props.has("shutter_open")) {
        const float open = node.props.get_float("shutter_open", 0.0f);
        require_float(node.props, "shutter_close", open, "motion blur (shutter_close != shutter_open)");
    }
    params.to_world = node.props.get_transform("to_world", Transform());
    if (!params.to_world.matrix().allFinite() || !params.to_world.inverse_matrix().allFinite())
        node.props.fail("to_world", "the sensor's to_world must be finite and invertible");
    return std::make_unique<PerspectiveCamera>(params, std::move(filter));
}

}  // namespace

std::unique_ptr<Camera> create_camera(const SceneNode& node) {
    if (node.type == "perspective") return create_perspective(node);
    node.fail(fmt::format("unknown sensor type '{}': expected perspective", node.type));
}

}  // namespace wb
