#include "app/core/emitter_subject.h"

#include "app/core/chi2_binding.h"
#include "validation/checks/chi2_request.h"

#include <fmt/format.h>

#include <cmath>

namespace wb::gui {

namespace {

using Segments = std::vector<std::pair<Vector3f, Vector3f>>;

// Segments of the circle of angular radius `angle` around `axis`.
void add_cone(Segments& out, const Vector3f& axis, float angle) {
    const Frame frame(axis);
    const int steps = 128;
    auto at = [&](int i) {
        const float phi = 2 * Pi * float(i) / steps;
        return frame.to_world(spherical_direction(angle, phi));
    };
    for (int i = 0; i < steps; ++i) out.emplace_back(at(i), at(i + 1));
}

// A world-space segment of the light seen from `ref`: its points' directions,
// finely enough that the arc on the sphere looks like one.
void add_projected_edge(Segments& out, const Point3f& ref, const Point3f& a, const Point3f& b) {
    const int steps = 24;
    std::optional<Vector3f> previous;
    for (int i = 0; i <= steps; ++i) {
        const Vector3f d = a + (b - a) * (float(i) / steps) - ref;
        const float length = d.norm();
        const std::optional<Vector3f> here = length > 1e-6f ? std::optional<Vector3f>(d / length) : std::nullopt;
        if (previous && here) out.emplace_back(*previous, *here);
        previous = here;
    }
}

class EmitterSubject final : public Subject {
public:
    explicit EmitterSubject(checks::EmitterView view) : view_(std::move(view)) {}
    SubjectDomain domain() const override { return SubjectDomain::Sphere; }
    SubjectPoint sample(float, const Point2f& u) const override {
        const auto d = checks::sample_emitter_direction(*view_.setup, view_.ref.p, u);
        if (!d) return {};
        return {d->wi, luminance(d->weight), d->wi.allFinite()};
    }
    float value(const Vector3f& wi) const override {
        return static_cast<float>(checks::emitter_solid_angle_pdf(*view_.setup, view_.ref.p, wi));
    }
    std::optional<Vector3f> toward_light() const override {
        const Vector3f d = view_.setup->centre - view_.ref.p;
        if (view_.setup->emitter->is_environment() || !(d.norm() > 0)) return std::nullopt;
        return d.normalized();
    }
    Segments outline() const override {
        const checks::EmitterSetup& s = *view_.setup;
        Segments out;
        for (const auto& [a, b] : s.edges) add_projected_edge(out, view_.ref.p, a, b);
        const Vector3f to_centre = s.centre - view_.ref.p;
        const float distance = to_centre.norm();
        if (s.radius > 0 && distance > s.radius) add_cone(out, to_centre / distance, std::asin(s.radius / distance));
        // A point light is a direction: a small ring marks it.
        if (s.emitter->is_delta() && distance > 0) add_cone(out, to_centre / distance, deg_to_rad(2.0f));
        return out;
    }
    std::string description() const override {
        const Point3f& p = view_.ref.p;
        return fmt::format("emitter {} from ({:.3g}, {:.3g}, {:.3g}){}{}", view_.setup->label(), p.x(), p.y(), p.z(),
                           view_.ref.behind ? ", behind the light" : "",
                           view_.ref.plane_chart ? ", binned in the light's plane" : "");
    }

private:
    checks::EmitterView view_;
};

}  // namespace

checks::EmitterView emitter_view(const Selection& s) { return checks::emitter_view(chi2_request(s)); }

std::unique_ptr<Subject> make_emitter_subject(const Selection& s) { return std::make_unique<EmitterSubject>(emitter_view(s)); }

}  // namespace wb::gui
