#include "renderer/core/pcg32.h"
#include "renderer/emitters/zoo/zoo.h"
#include "renderer/warps/warps.h"
#include "run_chi2_case.h"
#include "validation/checks/emitter_checks.h"
#include "validation/checks/bsdf_tasks.h"

#include <gtest/gtest.h>

namespace wb::checks {
namespace {

// Every correct light passes chi2 from every one of its reference points
// (at the significance of a single test: a correct sampler fails 1 % of
// seeds, these are fixed).
TEST(EmitterChecks, CorrectLightsPassChiSquareFromEveryReferencePoint) {
    for (const std::string& kind : emitter_kinds()) {
        const auto setup = make_emitter_setup(kind);
        if (setup->emitter->is_delta()) continue;
        for (const ReferencePoint& ref : setup->references) {
            const Chi2Case c = make_emitter_case(setup, ref, 3);
            const stats::Chi2Result r = test::run(c, 200'000, 3);
            EXPECT_TRUE(r.accepted) << c.name << ": " << r.reason << " (p " << r.p_value << ")";
        }
    }
}

TEST(EmitterChecks, CorrectLightsAreConsistent) {
    for (const std::string& kind : emitter_kinds()) {
        const CheckOutcome o = check_emitter_consistency(*make_emitter_setup(kind), 5000, 1);
        EXPECT_TRUE(o.passed) << kind << ": " << o.reason;
        EXPECT_GT(o.samples, 0u);
    }
}

TEST(EmitterChecks, ReferencePointsCoverTheIssuesCases) {
    auto names = [](const std::string& kind) {
        std::vector<std::string> n;
        const auto setup = make_emitter_setup(kind);
        for (const auto& r : setup->references) n.push_back(r.name);
        return n;
    };
    EXPECT_EQ(names("sphere"), (std::vector<std::string>{"far", "close", "inside"}));
    EXPECT_EQ(names("rectangle"), (std::vector<std::string>{"far", "close", "grazing", "back"}));
    EXPECT_EQ(names("disk"), (std::vector<std::string>{"far", "close", "grazing", "back"}));
    EXPECT_EQ(names("mesh"), (std::vector<std::string>{"far", "close", "grazing", "back"}));
    EXPECT_EQ(names("cube"), (std::vector<std::string>{"far", "close", "inside"}));
    // Grazing is 1.5 degrees above the plane of the light, outside it, and
    // the flat lights are binned there in their plane's chart.
    const auto rectangle = make_emitter_setup("rectangle");
    const ReferencePoint& grazing = rectangle->references[2];
    EXPECT_NEAR(std::asin(grazing.p.z() / grazing.p.norm()), deg_to_rad(1.5f), 1e-4);
    EXPECT_GT(std::max(std::abs(grazing.p.x()), std::abs(grazing.p.y())), 0.5f);
    EXPECT_TRUE(grazing.plane_chart);
    EXPECT_EQ(make_emitter_case(rectangle, grazing, 1).domain->name(), "plane of the light");
    EXPECT_FALSE(rectangle->references[0].plane_chart);
    EXPECT_TRUE(rectangle->references[3].behind);
    EXPECT_FALSE(rectangle->references[0].behind);
    EXPECT_THROW(make_emitter_setup("spotlight"), InputError);
    EXPECT_THROW(make_emitter_setup("sphere", "area_pdf_area_measure"), InputError);
}

// The workbench's light: placed by size and tilt, seen from one point,
// which is the setup's only reference; behind and the plane chart follow
// where the point is.
TEST(EmitterChecks, EmitterViewPlacesTheLightAndItsPoint) {
    EmitterPlacement placement;
    placement.size = 2;
    placement.tilt_deg = 90;  // the rectangle's normal turns from +z to -y
    const EmitterView view = make_emitter_view("rectangle", placement, 4, 90, 90);  // the point on +y
    ASSERT_EQ(view.setup->references.size(), 1u);
    EXPECT_NEAR(view.ref.p.y(), 4, 1e-5);
    EXPECT_TRUE(view.ref.behind);
    EXPECT_FALSE(view.ref.plane_chart);
    ASSERT_TRUE(view.setup->plane);
    EXPECT_NEAR(view.setup->plane->half_extent, 1, 1e-6);
    EXPECT_EQ(view.setup->edges.size(), 4u);
    // From behind every sample carries zero weight; consistency holds.
    EXPECT_TRUE(check_emitter_consistency(*view.setup, 2000, 1).passed);
    const auto d = sample_emitter_direction(*view.setup, view.ref.p, Point2f(0.3f, 0.6f));
    ASSERT_TRUE(d);
    EXPECT_TRUE((d->weight == 0).all());
    const EmitterView front = make_emitter_view("rectangle", placement, 4, 90, 270);
    EXPECT_FALSE(front.ref.behind);
    EXPECT_GT(luminance(sample_emitter_direction(*front.setup, front.ref.p, Point2f(0.3f, 0.6f))->weight), 0);
    EXPECT_TRUE(make_emitter_view("rectangle", {}, 4, 85, 0).ref.plane_chart);
    EXPECT_EQ(make_emitter_view("zoo/area_pdf_area_measure", {}, 4, 30, 0).setup->label(), "zoo/area_pdf_area_measure");
    // Inside a sphere or cube light its inner side is its back.
    EXPECT_TRUE(make_emitter_view("sphere", {}, 0.3f, 30, 0).ref.behind);
    EXPECT_FALSE(make_emitter_view("sphere", {}, 0.6f, 30, 0).ref.behind);
    EXPECT_TRUE(make_emitter_view("cube", placement, 0.9f, 60, 20).ref.behind);
    EXPECT_FALSE(make_emitter_view("cube", placement, 2.0f, 60, 20).ref.behind);
    EXPECT_THROW(make_emitter_view("zoo/nothing", {}, 4, 30, 0), InputError);
    EXPECT_THROW(make_emitter_view("sphere", {}, 0, 30, 0), InputError);
}

// A sample hidden behind the near faces of a cube is absorbed, not counted
// in the direction of its (hidden) point.
TEST(EmitterChecks, HiddenCubeFacesAreAbsorbed) {
    const auto setup = make_emitter_setup("cube");
    const Chi2Case c = make_emitter_case(setup, setup->references[0], 1);
    IndependentSampler sampler(1, 2);
    sampler.start_stream(0);
    stats::SampleColumns samples(4000);
    c.sample(sampler, samples.size(), samples);
    int absorbed = 0;
    for (const uint8_t a : samples.absorbed) absorbed += a;
    // From afar about half of the cube's area faces away.
    EXPECT_GT(absorbed, 1400);
    EXPECT_LT(absorbed, 2600);
}

// The chi2 case's pdf, whose rays are cast in packets (Accel::intersect_n),
// is emitter_solid_angle_pdf's one ray at a time: zero on the same
// directions, and elsewhere equal but for the packet kernel's last-bit
// rounding of the hit distance (measured below 2e-6 relative), for every
// shaped light from each of its reference points, on directions toward the
// light (the case's own samples) and at random.
TEST(EmitterChecks, BatchedPdfIsTheOneRayPdf) {
    for (const std::string kind : {"sphere", "rectangle", "disk", "mesh", "cube"}) {
        const auto setup = make_emitter_setup(kind);
        for (const ReferencePoint& ref : setup->references) {
            const Chi2Case c = make_emitter_case(setup, ref, 1);
            IndependentSampler sampler(1, 5);
            sampler.start_stream(0);
            stats::SampleColumns samples(2000);
            c.sample(sampler, samples.size(), samples);
            std::vector<stats::Vec3> d;
            for (size_t i = 0; i < samples.size(); ++i)
                if (!samples.absorbed[i]) d.push_back(samples.get(i).point);
            PCG32 rng(11, 3);
            for (int k = 0; k < 1000; ++k)
                d.push_back(warp::square_to_uniform_sphere({rng.next_float(), rng.next_float()}).cast<double>());
            std::vector<double> batch(d.size());
            c.pdf(d.size(), d.data(), batch.data());
            int nonzero = 0;
            for (size_t i = 0; i < d.size(); ++i) {
                const double one = emitter_solid_angle_pdf(*setup, ref.p, d[i].cast<float>().normalized());
                ASSERT_EQ(one > 0, batch[i] > 0) << kind << " " << ref.name << " direction " << d[i].transpose();
                ASSERT_NEAR(batch[i], one, 2e-6 * one) << kind << " " << ref.name << " direction " << d[i].transpose();
                nonzero += one > 0;
            }
            if (!ref.behind) EXPECT_GT(nonzero, 500) << kind << " " << ref.name;
        }
    }
}

// Each zoo entry fails the check it names, and only passes the other.
TEST(EmitterChecks, EveryZooEntryFailsTheCheckItNames) {
    for (const emitter_zoo::Entry& e : emitter_zoo::catalog()) {
        const auto setup = make_emitter_setup(e.shape, e.name);
        bool chi2_caught = false;
        for (const ReferencePoint& ref : setup->references) {
            const stats::Chi2Result r = test::run(make_emitter_case(setup, ref, 1), 100'000, 1);
            chi2_caught = chi2_caught || !r.accepted;
        }
        const CheckOutcome o = check_emitter_consistency(*setup, 5000, 1);
        if (e.caught_by == "emitter_chi2") EXPECT_TRUE(chi2_caught) << e.name;
        else EXPECT_FALSE(o.passed) << e.name;
    }
}

TEST(EmitterChecks, ZooReasonsNameTheBug) {
    const CheckOutcome back = check_emitter_consistency(*make_emitter_setup("rectangle", "back_emission_in_eval"), 2000, 1);
    EXPECT_FALSE(back.passed);
    EXPECT_NE(back.reason.find("ref=back"), std::string::npos) << back.reason;
    const CheckOutcome area = check_emitter_consistency(*make_emitter_setup("rectangle", "area_pdf_area_measure"), 2000, 1);
    EXPECT_FALSE(area.passed);
    EXPECT_NE(area.reason.find("pdf"), std::string::npos) << area.reason;
    // The uniform triangle choice keeps sample() and pdf() in agreement:
    // only the distribution of the directions shows it.
    EXPECT_TRUE(check_emitter_consistency(*make_emitter_setup("mesh", "mesh_uniform_triangle_choice"), 2000, 1).passed);
}

}  // namespace
}  // namespace wb::checks

// The records of check --plugin, of Python's check_emitter and of the
// timeouts are made by run_chi2_record: it keeps the case's integration
// (a light's outline resolved, not halved into ever smaller cubature
// rectangles that, unresolved, cost 30 times as much and fall short of the
// tolerance), so its statistic is the built-in suite's.
TEST(EmitterChecks, ChiSquareRecordsKeepTheCaseIntegration) {
    const auto setup = make_emitter_setup("rectangle");
    const Chi2Case c = make_emitter_case(setup, setup->references[0], 5);
    ASSERT_TRUE(c.resolve_edges);
    const stats::Chi2Result direct = test::run(c, 50'000, 5);
    const CheckRecord record = run_chi2_record("rectangle", c, 50'000, 5, 0.01);
    EXPECT_GT(direct.edge_cells, 0);
    EXPECT_EQ(record.statistic, direct.statistic);
    EXPECT_EQ(record.dof, direct.dof);
}
