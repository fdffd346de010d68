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

    // Without fov, Mitsuba derives it from a 50 mm lens on a 36 mm wide film.
    const float default_fov = rad_to_deg(2.0f * std::atan(18.0f / 50.0f));
    const float fov = node.props.get_float("fov", default_fov);
    if (!(fov > 0.0f && fov < 180.0f))
        node.props.fail("fov", fmt::format("fov {} is invalid: expected degrees strictly between 0 and 180", fov));
    params.fov_x_degrees = horizontal_fov(fov, parse_fov_axis(node), aspect);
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
