// The envmap emitter against Mitsuba 3's own eval (tests/data/mitsuba-envmap-probes/values.json,
// written by scripts/mitsuba-envmap-probes): the direction <-> texel
// mapping, the orientation, the bilinear lookup, the padding of tiny images,
// scale and to_world; and its sampling's own consistency.
#include "renderer/core/sampler.h"
#include "renderer/core/simd_isa.h"
#include "renderer/emitters/envmap.h"
#include "renderer/scene/scene.h"

#include "../scene/scene_test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace wb {
namespace envmap_test {

using nlohmann::json;

std::string probe_dir() { return test::source_path("tests/data/mitsuba-envmap-probes"); }

const json& values() {
    static const json table = [] {
        std::ifstream in(probe_dir() + "/values.json");
        return json::parse(in);
    }();
    return table;
}

std::unique_ptr<Scene> envmap_scene(const std::string& image, float scale, const std::string& to_world_xml) {
    const std::string xml = fmt::format(R"(<scene version="3.0.0">
<integrator type="path"/>
<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
<emitter type="envmap"><string name="filename" value="{}/{}"/><float name="scale" value="{}"/>{}</emitter>
</scene>
)",
                                        probe_dir(), image, scale, to_world_xml);
    return Scene::build(*parse_scene_string(xml, "envmap-values.xml"));
}

Vector3f vec(const json& v) { return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()}; }

TEST(EnvmapMitsuba, EvalAgreesWithMitsubaAlongEveryDirection) {
    size_t compared = 0;
    for (const json& c : values().at("cases")) {
        const auto scene = envmap_scene(c.at("image"), c.at("scale"), c.at("to_world_xml"));
        ASSERT_EQ(scene->emitters().size(), 1u);
        const Emitter& e = *scene->emitters()[0];
        ASSERT_TRUE(e.is_environment());
        for (const json& r : c.at("eval")) {
            const Vector3f d = vec(r.at("d")).normalized();
            const Color3f ours = e.eval(EmitterQuery::escaped(Point3f(0, 0, 0), d));
            for (int ch = 0; ch < 3; ++ch) {
                const double theirs = r.at("radiance")[ch];
                EXPECT_NEAR(ours[ch], theirs, 1e-4 * std::max(1.0, std::abs(theirs)))
                    << c.at("image") << " " << c.at("to_world_xml") << " d=" << r.at("d") << " channel " << ch;
            }
            ++compared;
        }
    }
    EXPECT_GE(compared, 600u);
}

// Power of the test above: the map turned by half a texel, or flipped
// upside down, disagrees with Mitsuba in most directions.
TEST(EnvmapMitsuba, AShiftedOrFlippedMapDisagrees) {
    const json& c = values().at("cases")[0];
    const auto scene = envmap_scene(c.at("image"), c.at("scale"), c.at("to_world_xml"));
    const auto& e = dynamic_cast<const EnvmapEmitter&>(*scene->emitters()[0]);
    size_t shifted_off = 0, flipped_off = 0, n = 0;
    for (const json& r : c.at("eval")) {
        const Vector3f d = vec(r.at("d")).normalized();
        const Point2f uv = EnvmapEmitter::direction_to_uv(d);
        const double theirs = r.at("radiance")[0];
        shifted_off += std::abs(e.lookup({uv.x() + 0.5f / 8, uv.y()}).x() - theirs) > 1e-3 * std::max(1.0, theirs);
        flipped_off += std::abs(e.lookup({uv.x(), 1 - uv.y()}).x() - theirs) > 1e-3 * std::max(1.0, theirs);
        ++n;
    }
    EXPECT_GT(shifted_off, n / 2);
    EXPECT_GT(flipped_off, n / 2);
}

TEST(EnvmapEmitter, SampleWeightIsEvalOverPdfAndPdfIntegratesToOne) {
    const auto scene = envmap_scene("quadrants.exr", 1.0f, "");
    const Emitter& e = *scene->emitters()[0];
    // Monte Carlo: E[1 / pdf] over the samples is the sphere's area 4 pi.
    double inverse_pdf_sum = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        EmitterQuery q(Point3f(0, 0, 0));
        const Point2f u((i + 0.5f) / n, std::fmod(0.6180339887f * float(i), 1.0f));
        const EmitterSample s = e.sample(q, u);
        ASSERT_GT(s.pdf, 0.0f);
        ASSERT_NEAR(e.pdf(q), s.pdf, 1e-5f * s.pdf);
        const Color3f L = e.eval(q);
        for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(s.weight[ch], L[ch] / s.pdf, 1e-5f * s.weight[ch] + 1e-12f);
        inverse_pdf_sum += 1.0 / s.pdf;
    }
    EXPECT_NEAR(inverse_pdf_sum / n, 4 * Pi, 0.01 * 4 * Pi);
}

TEST(EnvmapEmitter, BatchedLookupsAreTheOneAtATimeLookups) {
    const auto scene = envmap_scene("quadrants.exr", 2.5f, "");
    const auto& e = dynamic_cast<const EnvmapEmitter&>(*scene->emitters()[0]);
    // Texel centres, the seam (u = 0 and 1, column -1), the poles' rows,
    // u outside [0, 1) (periodic) and v outside (clamped), then random points.
    std::vector<Point2f> uv = {{0, 0}, {1, 1}, {0, 0.5f}, {1, 0.5f}, {0.999999f, 0.3f}, {-0.25f, 0.7f},
                               {1.75f, 0.2f}, {0.5f, -0.1f}, {0.5f, 1.1f}, {0.125f, 0.25f}, {0.375f, 1}};
    Sampler sampler(1, 3);
    sampler.start_stream(0);
    while (uv.size() < 1003) uv.push_back(sampler.next_2d());  // a short last group at every width
    for (const simd::Isa isa : simd::available_isas()) {
        const simd::ScopedIsa forced(isa);
        std::vector<Color3f> batch(uv.size());
        e.lookup_n(uv.size(), uv.data(), batch.data());
        for (size_t i = 0; i < uv.size(); ++i)
            ASSERT_TRUE((batch[i] == e.lookup(uv[i])).all())
                << simd::to_string(isa) << " uv " << uv[i].transpose() << ": " << batch[i].transpose() << " vs "
                << e.lookup(uv[i]).transpose();
    }
}

TEST(EnvmapEmitter, BadInputIsAnInputError) {
    EXPECT_THROW(envmap_scene("missing.exr", 1.0f, ""), InputError);
    EXPECT_THROW(envmap_scene("quadrants.exr", -1.0f, ""), InputError);
}

}  // namespace envmap_test
}  // namespace wb
