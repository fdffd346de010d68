#include "app/core/report_file.h"

#include "renderer/core/log.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

namespace wb::gui {

namespace fs = std::filesystem;

namespace {

// DIR/results.json first, then every other *.json in DIR in name order;
// the first that reads as regress results wins.
OpenedReport open_directory(const fs::path& dir) {
    std::vector<fs::path> candidates;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file() && entry.path().extension() == ".json") candidates.push_back(entry.path());
    std::sort(candidates.begin(), candidates.end(), [](const fs::path& a, const fs::path& b) {
        const bool a_first = a.filename() == "results.json", b_first = b.filename() == "results.json";
        return a_first != b_first ? a_first : a < b;
    });
    for (const fs::path& p : candidates) {
        try {
            return {p.string(), regress::read_results_json(p.string())};
        } catch (const InputError&) {
            // Not a results file (e.g. a check --json file): try the next.
        }
    }
    throw InputError(dir.string(), 0,
                     "no `warpbench regress --json` results in this folder; write them with "
                     "`warpbench regress --report DIR --json DIR/results.json`");
}

}  // namespace

OpenedReport open_report(const std::string& path) {
    if (!fs::exists(path)) throw InputError(path, 0, "no such file or folder");
    if (fs::is_directory(path)) return open_directory(path);
    return {path, regress::read_results_json(path)};
}

const regress::CaseResult& find_case(const OpenedReport& report, const std::string& name) {
    for (const auto& c : report.results.cases)
        if (c.name == name) return c;
    std::string names;
    for (const auto& c : report.results.cases) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError(report.json, 0, fmt::format("no case '{}'; the cases are: {}", name, names));
}

}  // namespace wb::gui
