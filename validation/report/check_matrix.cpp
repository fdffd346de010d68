#include "validation/report/check_matrix.h"

#include "validation/report/junit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace wb::report {

std::string p_value_color(double p) {
    const double t = std::clamp((-std::log10(std::max(p, 1e-300)) - 1.0) / 5.0, 0.0, 1.0);
    return fmt::format("hsl({:.0f} 60% 55%)", 130.0 * (1.0 - t));
}

namespace {

// Numbers sort numerically, anything else lexically.
bool value_less(const std::string& a, const std::string& b) {
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
    if (*end_a == 0 && *end_b == 0 && end_a != a.c_str() && end_b != b.c_str()) return x < y;
    return a < b;
}
using ValueSet = std::set<std::string, decltype(&value_less)>;

// Records without parameters are listed one per row under this key.
const std::string ListKey = "check";

struct Entry {
    size_t index;
    CheckName name;
};

std::string joined_except(const std::map<std::string, std::string>& parameters, const std::string& column) {
    std::string out;
    for (const auto& [key, value] : parameters)
        if (key != column) out += (out.empty() ? "" : " ") + key + "=" + value;
    return out.empty() ? "\u2014" : out;
}

std::string cell(const CheckRecord& r, size_t index) {
    const std::string text = r.p_value ? fmt::format("{:.2g}", *r.p_value) : (r.passed ? "pass" : "fail");
    const std::string color = r.p_value ? p_value_color(*r.p_value) : (r.passed ? "hsl(130 60% 55%)" : "hsl(0 60% 55%)");
    return fmt::format("<td class='cell{}' data-check='{}' style='background:{}' title='{}'>{}</td>",
                       r.as_expected() ? "" : " unexpected", index, color, xml_escape(r.name + ": " + r.reason), text);
}

std::string group_matrix(const std::string& group, const std::vector<Entry>& entries,
                         const std::vector<CheckRecord>& records) {
    std::map<std::string, ValueSet> values;
    for (const Entry& e : entries)
        for (const auto& [key, value] : e.name.parameters) values.try_emplace(key, &value_less).first->second.insert(value);
    std::string column;
    for (const auto& [key, set] : values)
        if (set.size() > 1 && key != ListKey && (column.empty() || key == "theta")) column = key;
    ValueSet columns(&value_less);
    if (!column.empty()) columns = values[column];
    std::map<std::string, std::map<std::string, size_t>> rows;
    for (const Entry& e : entries) {
        const auto found = e.name.parameters.find(column);
        rows[joined_except(e.name.parameters, column)][found == e.name.parameters.end() ? "" : found->second] = e.index;
    }
    size_t unexpected = 0;
    for (const Entry& e : entries) unexpected += records[e.index].as_expected() ? 0 : 1;
    std::string html = fmt::format("<div class='panel'><h3>{} <span class='muted'>({} checks{})</span></h3>"
                                   "<table class='matrix'><tr><th class='name'>{}</th>",
                                   xml_escape(group), entries.size(),
                                   unexpected ? fmt::format(", <b style='color:var(--fail)'>{} unexpected</b>", unexpected) : "",
                                   column.empty() ? "" : xml_escape("parameters \\ " + column));
    if (column.empty()) html += "<th>p</th>";
    for (const std::string& c : columns) html += fmt::format("<th>{}</th>", xml_escape(c));
    html += "</tr>";
    for (const auto& [row, cells] : rows) {
        html += fmt::format("<tr><td class='name'>{}</td>", xml_escape(row));
        if (column.empty()) html += cell(records[cells.begin()->second], cells.begin()->second);
        for (const std::string& c : columns) {
            const auto found = cells.find(c);
            html += found == cells.end() ? "<td></td>" : cell(records[found->second], found->second);
        }
        html += "</tr>";
    }
    return html + "</table></div>";
}

}  // namespace

std::string check_matrices_html(const CheckResults& checks) {
    std::map<std::string, std::vector<Entry>> groups;
    for (size_t i = 0; i < checks.records.size(); ++i) {
        CheckName name = parse_check_name(checks.records[i].name);
        // Records without parameters (warps, one-off checks) share one table per kind.
        if (name.parameters.empty()) {
            name.parameters[ListKey] = name.group;
            name.group = checks.records[i].kind.empty() ? "checks" : checks.records[i].kind;
        }
        groups[name.group].push_back({i, std::move(name)});
    }
    std::string html = "<div class='check-groups'>";
    for (const auto& [group, entries] : groups) html += group_matrix(group, entries, checks.records);
    return html + "</div>";
}

}  // namespace wb::report
