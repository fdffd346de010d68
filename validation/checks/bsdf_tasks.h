// The checks `warpbench check` runs on one BSDF configuration, as a list of
// tasks: at each incidence angle of the chi2 sweep a chi2 test (unless the
// BSDF is Dirac) and a consistency check, and at each angle of the
// stability sweep a stability check. The plugin suite runs them on a
// plugin's BSDFs; check_bsdf() on any wb::BSDF (the Python module's
// check_bsdf and warpbench.mitsuba).
#pragma once

#include "validation/checks/bsdf_checks.h"
#include "validation/checks/record.h"
#include "validation/checks/suite.h"

#include <functional>
#include <string>
#include <vector>

namespace wb::checks {

struct BsdfTask {
    std::string name;  // "bsdf LABEL theta=T", "consistency LABEL theta=T", "stability LABEL theta=T"
    std::string kind;  // "chi2", "consistency", "stability"
    bool statistical = false;  // counts in the Sidak correction (chi2)
    std::function<CheckRecord(uint64_t seed, double significance)> run;
};

struct BsdfTaskOptions {
    std::vector<float> chi2_thetas;      // chi2 and consistency; empty: chi2_thetas(transmissive)
    std::vector<float> stability_thetas;  // empty: stability_thetas(transmissive)
    SuiteBudget budget = suite_budget(SuiteLevel::Default);
    std::vector<std::string> kinds = {"chi2", "consistency", "stability"};  // which checks
};

// The tasks of one configuration called `label`. `make_setup` builds the
// BSDF for each task when it runs (a plugin suite runs tasks in child
// processes).
std::vector<BsdfTask> bsdf_tasks(const std::string& label, std::function<BsdfSetup()> make_setup, bool transmissive,
                                 bool dirac, const BsdfTaskOptions& options);

// The record of a consistency, stability or batch check (no seconds).
CheckRecord outcome_record(const std::string& name, const std::string& kind, const CheckOutcome& o);

// Runs one chi2 case with `samples` samples on its own grid: its record.
CheckRecord run_chi2_record(const std::string& name, const Chi2Case& c, uint64_t samples, uint64_t seed,
                            double significance);

// Runs the tasks of `setup` in order, each with seed test_seed(seed, name)
// and the chi2 tests at the Sidak-corrected level of `significance` over
// their number. Exceptions propagate (the BSDF's own, e.g. a Python error).
std::vector<CheckRecord> check_bsdf(const std::string& label, const BsdfSetup& setup, const BsdfTaskOptions& options,
                                    uint64_t seed, double significance);

}  // namespace wb::checks
