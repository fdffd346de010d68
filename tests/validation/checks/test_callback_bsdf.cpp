#include "validation/checks/callback_bsdf.h"

#include "validation/checks/bsdf_checks.h"
#include "validation/checks/bsdf_tasks.h"

#include <gtest/gtest.h>

#include <memory>

using namespace wb;
using namespace wb::checks;

namespace {

// Callbacks forwarding to a built-in BSDF, counting their calls; eta is
// left for CallbackBSDF to derive.
struct Forwarding {
    std::shared_ptr<const BSDF> inner;
    std::shared_ptr<int> sample_calls = std::make_shared<int>(0), query_calls = std::make_shared<int>(0);

    BsdfCallbacks callbacks(const BsdfSetup& s) const {
        BsdfCallbacks c;
        auto inner_bsdf = inner;
        auto samples = sample_calls, queries = query_calls;
        c.sample = [inner_bsdf, samples](SampleBatch& b) {
            ++*samples;
            for (size_t i = 0; i < b.n; ++i) {
                BSDFQuery rec(b.wi[i]);
                const BSDFSample r = inner_bsdf->sample(rec, b.u_lobe[i], b.u[i]);
                b.wo[i] = rec.wo;
                b.weight[i] = r.weight;
                b.pdf[i] = r.pdf;
            }
        };
        c.eval = [inner_bsdf, queries](size_t n, const Vector3f* wi, const Vector3f* wo, Color3f* out) {
            ++*queries;
            for (size_t i = 0; i < n; ++i) out[i] = inner_bsdf->eval(BSDFQuery(wi[i], wo[i]));
        };
        c.pdf = [inner_bsdf, queries](size_t n, const Vector3f* wi, const Vector3f* wo, float* out) {
            ++*queries;
            for (size_t i = 0; i < n; ++i) out[i] = inner_bsdf->pdf(BSDFQuery(wi[i], wo[i]));
        };
        c.transmissive = inner->has_transmission();
        c.int_ior = s.int_ior;
        c.ext_ior = s.ext_ior;
        return c;
    }
};

BsdfSetup wrapped(const BsdfSetup& builtin, const Forwarding& f) {
    BsdfSetup s = builtin;
    s.bsdf = std::make_shared<CallbackBSDF>(f.callbacks(builtin));
    return s;
}

}  // namespace

TEST(CallbackBsdf, DerivesEtaFromTheSideOfWo) {
    const BsdfSetup glass = make_bsdf_setup("roughdielectric", {{"alpha", "0.3"}, {"int_ior", "1.5"}, {"ext_ior", "1"}});
    const Forwarding f{glass.bsdf};
    const BsdfSetup s = wrapped(glass, f);
    IndependentSampler sampler(1, 4);
    sampler.start_stream(0);
    int refracted = 0;
    for (int i = 0; i < 200; ++i) {
        BSDFQuery mine(incident_direction(30)), theirs(incident_direction(30));
        const float u_lobe = sampler.next_1d();
        const Point2f u = sampler.next_2d();
        s.bsdf->sample(mine, u_lobe, u);
        glass.bsdf->sample(theirs, u_lobe, u);
        EXPECT_EQ(mine.wo, theirs.wo);
        EXPECT_FLOAT_EQ(mine.eta, theirs.eta);
        refracted += mine.wo.z() < 0;
    }
    EXPECT_GT(refracted, 50);
}

// The checks give the built-in's own numbers through the callbacks, and
// query them in batches: a handful of calls, not one per sample.
TEST(CallbackBsdf, ChecksSeeTheSameBsdfInBatches) {
    const BsdfSetup glass = make_bsdf_setup("roughdielectric", {{"alpha", "0.2"}});
    const Forwarding f{glass.bsdf};
    const BsdfSetup s = wrapped(glass, f);
    const Vector3f wi = incident_direction(60);
    const CheckOutcome expected = check_consistency(glass, wi, 10000, 5);
    const CheckOutcome got = check_consistency(s, wi, 10000, 5);
    EXPECT_TRUE(got.passed) << got.reason;
    EXPECT_EQ(got.statistic, expected.statistic);
    EXPECT_EQ(*f.sample_calls, 3);  // ceil(10000 / 4096)
    EXPECT_EQ(*f.query_calls, 3 * 3);  // pdf, eval, eval of the swapped pair per batch
    const CheckOutcome stable = check_stability(s, wi, 5000, 5);
    EXPECT_TRUE(stable.passed) << stable.reason;
    EXPECT_EQ(stable.statistic, 0);
}

TEST(CallbackBsdf, CheckBsdfRunsTheTasksOfOneConfiguration) {
    const BsdfSetup diffuse = make_bsdf_setup("diffuse", {});
    const Forwarding f{diffuse.bsdf};
    BsdfTaskOptions options;
    options.chi2_thetas = {0, 60};
    options.stability_thetas = {30};
    options.budget = {50'000, 2'000, 1'000};
    const std::vector<CheckRecord> records = check_bsdf("wrapped", wrapped(diffuse, f), options, 1, 0.01);
    ASSERT_EQ(records.size(), 5u);
    EXPECT_EQ(records[0].name, "bsdf wrapped theta=0");
    EXPECT_EQ(records[1].name, "consistency wrapped theta=0");
    EXPECT_EQ(records[4].name, "stability wrapped theta=30");
    for (const CheckRecord& r : records) EXPECT_TRUE(r.passed) << r.name << ": " << r.reason;
    options.kinds = {"chi2"};
    EXPECT_EQ(check_bsdf("wrapped", wrapped(diffuse, f), options, 1, 0.01).size(), 2u);
    // A bug is caught: the zoo's cosine-sampled diffuse with a uniform pdf.
    const BsdfSetup zoo = make_bsdf_setup("zoo/diffuse_uniform_pdf", {});
    const std::vector<CheckRecord> caught = check_bsdf("zoo", wrapped(zoo, Forwarding{zoo.bsdf}), options, 1, 0.01);
    EXPECT_FALSE(caught[0].passed);
}
