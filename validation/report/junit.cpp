#include "validation/report/junit.h"

#include "renderer/image/atomic_file.h"

namespace wb::report {

std::string xml_escape(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                // XML 1.0 forbids most control characters even when escaped.
                if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
        }
    }
    return out;
}

namespace {

std::string testcase(const std::string& classname, const std::string& name, double seconds, const std::string& body) {
    const std::string open = fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"{:.3f}\"", xml_escape(classname),
                                         xml_escape(name), seconds);
    return body.empty() ? open + "/>\n" : open + ">\n" + body + "    </testcase>\n";
}

std::string outcome(const char* element, const std::string& message) {
    return fmt::format("      <{} message=\"{}\">{}</{}>\n", element, xml_escape(message), xml_escape(message), element);
}

std::string regress_suite(const regress::SuiteResult& results) {
    std::string cases;
    double seconds = 0;
    for (const regress::CaseResult& c : results.cases) {
        std::string body;
        if (c.verdict == regress::Verdict::Fail) body = outcome("failure", c.reason);
        if (c.verdict == regress::Verdict::Error) body = outcome("error", c.reason);
        cases += testcase("regress." + c.integrator, c.name, c.seconds, body);
        seconds += c.seconds;
    }
    return fmt::format("  <testsuite name=\"regress\" tests=\"{}\" failures=\"{}\" errors=\"{}\" time=\"{:.3f}\">\n{}  </testsuite>\n",
                       results.cases.size(), results.count(regress::Verdict::Fail),
                       results.count(regress::Verdict::Error), seconds, cases);
}

std::string check_suite(const CheckResults& checks) {
    std::string cases;
    double seconds = 0;
    for (const CheckRecord& r : checks.records) {
        const std::string message =
            r.as_expected() ? "" : fmt::format("expected {}, {}: {}", r.expected, r.passed ? "passed" : "failed", r.reason);
        const std::string classname = r.plugin.empty() ? "check." + r.kind : "plugin." + r.kind;
        const std::string name = r.plugin.empty() ? r.name : fmt::format("{} [{}]", r.name, r.plugin);
        cases += testcase(classname, name, r.seconds, message.empty() ? "" : outcome("failure", message));
        seconds += r.seconds;
    }
    return fmt::format("  <testsuite name=\"check\" tests=\"{}\" failures=\"{}\" errors=\"0\" time=\"{:.3f}\">\n{}  </testsuite>\n",
                       checks.records.size(), checks.unexpected(), seconds, cases);
}

}  // namespace

std::string junit_xml(const regress::SuiteResult& regress, const CheckResults* checks) {
    const size_t tests = regress.cases.size() + (checks ? checks->records.size() : 0);
    const size_t failures = regress.count(regress::Verdict::Fail) + (checks ? checks->unexpected() : 0);
    std::string xml = fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                                  "<testsuites name=\"warpbench\" tests=\"{}\" failures=\"{}\" errors=\"{}\">\n",
                                  tests, failures, regress.count(regress::Verdict::Error));
    // `check --junit` has no regression cases: no empty suite for them.
    if (!checks || !regress.cases.empty()) xml += regress_suite(regress);
    if (checks) xml += check_suite(*checks);
    return xml + "</testsuites>\n";
}

void write_junit(const std::string& path, const regress::SuiteResult& regress, const CheckResults* checks) {
    write_text_file(path, junit_xml(regress, checks));
}

}  // namespace wb::report
