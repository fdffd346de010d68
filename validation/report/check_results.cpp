#include "validation/report/check_results.h"

#include "renderer/core/log.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace wb::report {

size_t CheckResults::unexpected() const {
    return size_t(std::count_if(records.begin(), records.end(), [](const CheckRecord& r) { return !r.as_expected(); }));
}

CheckResults load_check_results(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "cannot open the check results");
    try {
        const nlohmann::json document = nlohmann::json::parse(in);
        CheckResults results{path, {}};
        for (const nlohmann::json& record : document.at("records")) results.records.push_back(checks::record_from_json(record));
        return results;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, 0, fmt::format("not a `warpbench check --json` file: {}", e.what()));
    }
}

CheckName parse_check_name(const std::string& name) {
    CheckName parsed;
    std::istringstream words(name);
    std::string word;
    while (words >> word) {
        const auto eq = word.find('=');
        if (eq != std::string::npos && eq > 0) {
            parsed.parameters[word.substr(0, eq)] = word.substr(eq + 1);
        } else if (parsed.parameters.empty()) {
            parsed.group += (parsed.group.empty() ? "" : " ") + word;
        }
    }
    return parsed;
}

}  // namespace wb::report
