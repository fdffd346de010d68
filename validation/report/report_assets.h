// The report's stylesheet and script, inlined into index.html so that the
// folder opens from disk with no network and no build step.
#pragma once

#include <string>

namespace wb::report {

// Keeps "</script>" inside strings from closing an inline script element.
std::string script_safe(std::string text);

extern const char* const ReportStyle;
// Runs first: records script errors and console.error calls in the DOM
// (body[data-wb-errors]) so that headless tests can read them with
// --dump-dom.
extern const char* const ErrorHookScript;
// The interactive parts: image viewers, error maps, check heatmaps.
extern const char* const ReportScript;

}  // namespace wb::report
