#include "validation/regress/suite.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <set>
#include <sstream>

namespace wb::regress {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Budget::to_string() const { return spp > 0 ? fmt::format("{} spp", spp) : fmt::format("{:g} s", seconds); }

std::string SuiteCase::reference_label() const {
    if (against) return fmt::format("{} ({})", against->integrator, against->budget.to_string());
    return reference ? fs::path(*reference).filename().string() : std::string("reference");
}

bool is_valid_case_name(const std::string& name) {
    if (name.empty()) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) return false;
    return true;
}

namespace {

const std::set<std::string> CaseKeys{"name",          "scene",      "integrator", "spp",        "seconds",
                                     "seed",          "reference",  "reference_spp", "against", "alpha",
                                     "pass_fraction", "max_relmse", "progressive", "defines",
                                     "block",         "renderer"};
const std::set<std::string> AgainstKeys{"integrator", "spp", "seconds", "seed"};

// Reads one suite entry, reporting errors against the suite file.
class CaseReader {
public:
    CaseReader(const std::string& file, const json& defaults) : file_(file), defaults_(defaults) {}

    SuiteCase read(const json& entry) const {
        if (!entry.is_object()) fail("", "each case must be an object");
        const std::string name = entry.contains("name") && entry["name"].is_string() ? entry["name"].get<std::string>() : "";
        if (!is_valid_case_name(name)) fail(name, "needs a \"name\" of letters, digits, '.', '_' or '-'");
        require_known_keys(entry, CaseKeys, name);
        const json merged = with_defaults(entry);

        SuiteCase c;
        c.name = name;
        c.scene = resolve(string_of(merged, "scene", name, true));
        c.test = render_spec(merged, name);
        c.progressive = boolean_of(merged, "progressive", name);
        c.renderer = string_of(merged, "renderer", name, false);
        c.thresholds.alpha = number_of(merged, "alpha", name, c.thresholds.alpha);
        c.thresholds.required_pass_fraction = number_of(merged, "pass_fraction", name, c.thresholds.required_pass_fraction);
        const uint32_t block = count_of(merged, "block", name, 1);
        if (block < 1 || block > uint32_t(std::numeric_limits<int>::max())) fail(name, "\"block\" must be at least 1");
        c.thresholds.block_size = static_cast<int>(block);
        if (merged.contains("max_relmse")) c.max_relmse = number_of(merged, "max_relmse", name, 0);
        if (merged.contains("defines")) {
            if (!merged["defines"].is_object()) fail(name, "\"defines\" must be an object of strings");
            for (const auto& [key, value] : merged["defines"].items()) {
                if (!value.is_string()) fail(name, "\"defines\" values must be strings");
                c.defines[key] = value.get<std::string>();
            }
        }
        const bool has_reference = merged.contains("reference"), has_against = merged.contains("against");
        if (has_reference == has_against) fail(name, "needs exactly one of \"reference\" (an EXR) or \"against\"");
        if (has_reference) {
            c.reference = resolve(string_of(merged, "reference", name, true));
            c.reference_render = c.test;
            c.reference_render.budget = {count_of(merged, "reference_spp", name, 1024), 0};
            c.reference_render.seed = c.test.seed + 1000003;  // independent of the test render
        } else {
            const json& against = merged["against"];
            if (!against.is_object()) fail(name, "\"against\" must be an object");
            require_known_keys(against, AgainstKeys, name);
            RenderSpec spec = render_spec(against, name);
            if (!against.contains("seed")) spec.seed = c.test.seed + 1000003;
            c.against = spec;
        }
        return c;
    }

private:
    [[noreturn]] void fail(const std::string& name, const std::string& what) const {
        throw InputError(file_, 0, name.empty() ? what : fmt::format("case '{}': {}", name, what));
    }

    void require_known_keys(const json& object, const std::set<std::string>& known, const std::string& name) const {
        for (const auto& [key, value] : object.items())
            if (!known.count(key)) fail(name, fmt::format("unknown key \"{}\"", key));
    }

    json with_defaults(const json& entry) const {
        json merged = defaults_;
        for (const auto& [key, value] : entry.items()) merged[key] = value;
        return merged;
    }

    std::string string_of(const json& o, const std::string& key, const std::string& name, bool required) const {
        if (!o.contains(key)) {
            if (required) fail(name, fmt::format("needs \"{}\"", key));
            return {};
        }
        if (!o[key].is_string()) fail(name, fmt::format("\"{}\" must be a string", key));
        return o[key].get<std::string>();
    }

    double number_of(const json& o, const std::string& key, const std::string& name, double fallback) const {
        if (!o.contains(key)) return fallback;
        if (!o[key].is_number() || o[key].get<double>() < 0)
            fail(name, fmt::format("\"{}\" must be a non-negative number", key));
        return o[key].get<double>();
    }

    // A non-negative whole number below 2^32 (sample counts, seeds).
    uint32_t count_of(const json& o, const std::string& key, const std::string& name, uint32_t fallback) const {
        if (!o.contains(key)) return fallback;
        const double value = number_of(o, key, name, fallback);
        if (value != std::floor(value) || value > 4294967295.0)
            fail(name, fmt::format("\"{}\" must be a whole number below 2^32", key));
        return static_cast<uint32_t>(value);
    }

    bool boolean_of(const json& o, const std::string& key, const std::string& name) const {
        if (!o.contains(key)) return false;
        if (!o[key].is_boolean()) fail(name, fmt::format("\"{}\" must be true or false", key));
        return o[key].get<bool>();
    }

    RenderSpec render_spec(const json& o, const std::string& name) const {
        RenderSpec spec;
        spec.integrator = string_of(o, "integrator", name, false);
        spec.seed = count_of(o, "seed", name, 1);
        spec.budget.spp = count_of(o, "spp", name, 0);
        spec.budget.seconds = number_of(o, "seconds", name, 0);
        if ((spec.budget.spp > 0) == (spec.budget.seconds > 0))
            fail(name, "needs exactly one positive budget: \"spp\" or \"seconds\"");
        return spec;
    }

    std::string resolve(const std::string& path) const {
        return (fs::path(file_).parent_path() / path).lexically_normal().string();
    }

    std::string file_;
    json defaults_;
};

// The line of byte `offset` (nlohmann counts bytes read, one past the error).
int line_of(const std::string& text, size_t offset) {
    const size_t end = std::min(offset == 0 ? 0 : offset - 1, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

}  // namespace

Suite load_suite(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in || fs::is_directory(path)) throw InputError(path, 0, "cannot open the suite file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_suite(text.str(), path);
}

Suite parse_suite(const std::string& text, const std::string& path) {
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(path, line_of(text, e.byte), fmt::format("not valid JSON: {}", e.what()));
    } catch (const json::exception& e) {
        // Numbers out of range (1e400) are not parse errors to nlohmann.
        throw InputError(path, 0, fmt::format("not valid JSON: {}", e.what()));
    }
    if (!document.is_object() || !document.contains("cases") || !document["cases"].is_array())
        throw InputError(path, 0, "expected an object with a \"cases\" array");
    const json defaults = document.value("defaults", json::object());
    if (!defaults.is_object()) throw InputError(path, 0, "\"defaults\" must be an object");
    for (const auto& [key, value] : defaults.items())
        if (key == "name" || !CaseKeys.count(key))
            throw InputError(path, 0, fmt::format("\"defaults\" cannot set \"{}\"", key));

    Suite suite{path, {}};
    const CaseReader reader(path, defaults);
    std::set<std::string> names;
    for (const json& entry : document["cases"]) {
        SuiteCase c = reader.read(entry);
        if (!names.insert(c.name).second) throw InputError(path, 0, fmt::format("case '{}' appears twice", c.name));
        suite.cases.push_back(std::move(c));
    }
    return suite;
}

}  // namespace wb::regress
