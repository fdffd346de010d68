#include "validation/report/check_data.h"

#include "renderer/image/atomic_file.h"
#include "validation/report/check_matrix.h"
#include "validation/report/report_assets.h"

#include <fmt/format.h>

namespace wb::report {

namespace fs = std::filesystem;
using nlohmann::json;

std::string histogram_script(size_t index, const json& histogram) {
    return fmt::format("(window.WB_CHECK_DATA = window.WB_CHECK_DATA || {{}})[{}] = {};\n", index,
                       script_safe(histogram.dump()));
}

json write_check_data(const fs::path& report_directory, const CheckResults& checks) {
    const fs::path folder = report_directory / "data" / "checks";
    fs::remove_all(folder);  // histograms of an earlier report
    json cells = json::object();
    for (size_t i = 0; i < checks.records.size(); ++i) {
        const CheckRecord& r = checks.records[i];
        if (!in_check_matrix(r)) continue;
        json cell = checks::to_json(r);
        cell["histogram"] = nullptr;
        if (r.histogram.complete()) {
            const std::string file = fmt::format("data/checks/{}.js", i);
            write_text_file((report_directory / file).string(), histogram_script(i, checks::to_json(r.histogram)));
            cell["histogram"] = file;
        }
        cells[std::to_string(i)] = cell;
    }
    return cells;
}

}  // namespace wb::report
