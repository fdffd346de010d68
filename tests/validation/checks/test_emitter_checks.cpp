#include "renderer/emitters/zoo/zoo.h"
#include "run_chi2_case.h"
#include "validation/checks/emitter_checks.h"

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
    EXPECT_EQ(names("rectangle"), (std::vector<std::string>{"far", "close", "back"}));
    EXPECT_EQ(names("mesh"), (std::vector<std::string>{"far", "close", "back"}));
    EXPECT_THROW(make_emitter_setup("spotlight"), InputError);
    EXPECT_THROW(make_emitter_setup("sphere", "area_pdf_area_measure"), InputError);
}

// A sample hidden behind the near faces of a cube is absorbed, not counted
// in the direction of its (hidden) point.
TEST(EmitterChecks, HiddenCubeFacesAreAbsorbed) {
    const auto setup = make_emitter_setup("cube");
    const Chi2Case c = make_emitter_case(setup, setup->references[0], 1);
    IndependentSampler sampler(1, 2);
    sampler.start_stream(0);
    std::vector<stats::Sample> samples(4000);
    c.sample(sampler, samples.size(), samples.data());
    int absorbed = 0;
    for (const stats::Sample& s : samples) absorbed += s.absorbed;
    // From afar about half of the cube's area faces away.
    EXPECT_GT(absorbed, 1400);
    EXPECT_LT(absorbed, 2600);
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
