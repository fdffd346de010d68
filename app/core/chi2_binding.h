// The chi2 test of a Selection, exactly as `warpbench chi2` runs it: the
// validation engine picks the domain (warped around sharp lobes), integrates
// the pdf and decides. The GUI only shows the result.
#pragma once

#include "app/core/background_job.h"
#include "app/core/selection.h"
#include "validation/checks/chi2_case.h"
#include "validation/stats/chi2.h"

#include <string>

namespace wb::gui {

struct Chi2Run {
    stats::Chi2Result result;
    std::string subject;  // what was tested, as the engine describes it
    double significance = 0.01;
};

// The engine's chi2 case for the selection (domain, grid, sampler, pdf).
checks::Chi2Case make_chi2_case(const Selection& selection);

// Throws wb::InputError for a bad selection.
Chi2Run run_chi2(const Selection& selection, JobControl& control);

}  // namespace wb::gui
