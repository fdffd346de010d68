// JUnit XML for CI systems: one <testsuite> for the regression cases and
// one for the checks, one <testcase> each. Failed cases carry <failure>,
// cases that could not be judged <error>.
#pragma once

#include "validation/regress/results_json.h"
#include "validation/report/check_results.h"

#include <string>

namespace wb::report {

std::string xml_escape(const std::string& text);

std::string junit_xml(const regress::SuiteResult& regress, const CheckResults* checks);

// Writes junit_xml atomically.
void write_junit(const std::string& path, const regress::SuiteResult& regress, const CheckResults* checks);

}  // namespace wb::report
