// Area lights against Mitsuba 3's own values (tests/data/mitsuba-values.json,
// written by `scripts/mitsuba-defaults values`): the radiance a ray finds on
// each side of a rectangle and a sphere, and the solid-angle density of a
// direction toward them (Mitsuba's emitter.pdf_direction of a
// sample_direction) from far, close and grazing reference points.
#include "renderer/emitters/emitter.h"
#include "renderer/scene/scene.h"
#include "renderer/shapes/intersection.h"

#include "../mitsuba_values_table.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace wb {
// Named, not anonymous: the unity build puts test files in one translation unit.
namespace mitsuba_emitter_values {

using nlohmann::json;

const json& table() { return test::mitsuba_values_table(); }

// The table holds 7 significant digits.
constexpr double Tolerance = 1e-4;

Vector3f vec(const json& v) { return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()}; }

std::unique_ptr<Scene> scene_with(const std::string& shape_xml) {
    const std::string xml = R"(<scene version="3.0.0">
<integrator type="depth"/>
<sensor type="perspective"><float name="fov" value="40"/>
<transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
<film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film>
</sensor>
)" + shape_xml + "\n</scene>\n";
    return Scene::build(*parse_scene_string(xml, "mitsuba-emitter-values.xml"));
}

TEST(MitsubaEmitterValues, AreaLightRadianceOnEachSide) {
    size_t compared = 0;
    for (const json& e : table().at("emitters")) {
        const auto scene = scene_with(e.at("xml"));
        ASSERT_EQ(scene->emitters().size(), 1u);
        const Emitter& emitter = *scene->emitters()[0];
        for (const json& r : e.at("radiance")) {
            const Ray3f ray(vec(r.at("o")), vec(r.at("d")));
            Intersection its;
            ASSERT_TRUE(scene->intersect(ray, its)) << e.at("shape") << " " << r.dump();
            const EmitterQuery q(ray.o, ray.d, its);
            const double ours = emitter.eval(q).x(), theirs = r.at("radiance");
            EXPECT_NEAR(ours, theirs, Tolerance * std::max(1.0, theirs)) << e.at("shape") << " " << r.dump();
            ++compared;
        }
    }
    EXPECT_GE(compared, 10u);
}

TEST(MitsubaEmitterValues, DirectionPdfs) {
    size_t compared = 0;
    double worst = 0.0;
    for (const json& e : table().at("emitters")) {
        const auto scene = scene_with(e.at("xml"));
        const Emitter& emitter = *scene->emitters()[0];
        for (const json& s : e.at("pdf")) {
            EmitterQuery q(vec(s.at("ref")));
            q.wi = vec(s.at("d"));
            q.p = vec(s.at("p"));
            q.n = vec(s.at("n"));
            q.distance = s.at("dist").get<float>();
            const double ours = emitter.pdf(q), exact = s.at("exact");
            // Seen from behind a one-sided light, Mitsuba's pdf_direction is 0
            // while its sample_direction reports the area density (as ours
            // does for both): the radiance there is 0, so no estimate depends
            // on it. Ours is compared with Mitsuba's sample_direction then.
            const double theirs = s.at("back").get<bool>() ? s.at("sample_pdf") : s.at("pdf");
            const double rel = std::abs(ours - theirs) / theirs;
            // Mitsuba computes a sphere's cone as 1 - cos theta_max in float,
            // which cancels for distant spheres (1.4e-4 off at distance 30,
            // radius 0.5); ours uses sin^2 / (1 + cos). Where the two differ by
            // more than the tolerance, ours must be the one within it of the
            // double-precision value the table holds ("exact").
            const bool closer = std::abs(ours - exact) <= std::abs(theirs - exact) &&
                                std::abs(ours - exact) <= Tolerance * exact;
            worst = std::max(worst, rel);
            EXPECT_TRUE(rel <= Tolerance || closer) << e.at("shape") << ": ours " << ours << ", Mitsuba " << theirs
                                                    << ", exact " << exact << " at " << s.dump();
            ++compared;
        }
    }
    EXPECT_GE(compared, 20u);
    std::cout << "compared " << compared << " direction pdfs, worst relative difference " << worst << "\n";
}

}  // namespace mitsuba_emitter_values
}  // namespace wb
