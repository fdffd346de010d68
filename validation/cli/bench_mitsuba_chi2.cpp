#include "validation/cli/bench_mitsuba_chi2.h"

#include "validation/cli/line_process.h"
#include "validation/cli/shell_command.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <filesystem>
#include <optional>
#include <vector>

namespace wb::cli {
namespace {

constexpr int SettleMilliseconds = 200;

struct PairedTimes {
    std::vector<double> ours, theirs;

    double median_ratio() const {
        std::vector<double> r;
        for (size_t i = 0; i < ours.size(); ++i) r.push_back(ours[i] / theirs[i]);
        std::sort(r.begin(), r.end());
        const size_t m = r.size() / 2;
        return r.size() % 2 ? r[m] : 0.5 * (r[m - 1] + r[m]);
    }
    std::pair<double, double> ratio_range() const {
        double lo = 1e30, hi = 0;
        for (size_t i = 0; i < ours.size(); ++i) lo = std::min(lo, ours[i] / theirs[i]), hi = std::max(hi, ours[i] / theirs[i]);
        return {lo, hi};
    }
};

double best_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// Mitsuba's seconds for one run of `name`, or why there are none.
std::optional<double> mitsuba_run(LineProcess& mitsuba, const std::string& name, std::string& why) {
    if (!mitsuba.write_line(name)) return why = "the script exited", std::nullopt;
    const auto line = mitsuba.read_line();
    if (!line) return why = "the script exited", std::nullopt;
    try {
        const nlohmann::json r = nlohmann::json::parse(*line);
        if (r.contains("error")) return why = fmt::format("'{}': {}", name, r.at("error").get<std::string>()), std::nullopt;
        return r.at("seconds").get<double>();
    } catch (const std::exception& e) {
        return why = fmt::format("unreadable line '{}': {}", *line, e.what()), std::nullopt;
    }
}

}  // namespace

void print_mitsuba_chi2_rows(const MitsubaChi2Options& o, const OurChi2Runs& ours) {
    namespace fs = std::filesystem;
    const fs::path err = fs::temp_directory_path() / fmt::format("wb_bench_mitsuba_chi2_{}.txt", ::getpid());
    fmt::print("against Mitsuba 3's chi2 (ChiSquareTest + BSDFAdapter, 1M samples, theta 60; warm-up not counted), "
               "{} rounds of ours then Mitsuba's on each case\n", o.repeats);
    LineProcess mitsuba(fmt::format("{} {}", shell_quoted(o.python), shell_quoted(o.script)), err);
    std::string version, why;
    try {
        if (const auto ready = mitsuba.read_line()) version = nlohmann::json::parse(*ready).at("version").get<std::string>();
    } catch (const std::exception& e) {
        why = e.what();
    }
    std::map<std::string, PairedTimes> times;
    // Each side's worker threads spin for a while after a run before they
    // sleep (TBB's and Dr.Jit's pools); a run started at once shares the
    // two cores with them (ours ran 20-27 % slower right after Mitsuba's).
    auto settle = [] { std::this_thread::sleep_for(std::chrono::milliseconds(SettleMilliseconds)); };
    for (int round = 0; round < o.repeats && !version.empty() && why.empty(); ++round)
        for (const auto& [name, run] : ours) {
            settle();
            const double our_seconds = run(round);
            settle();
            const auto theirs = mitsuba_run(mitsuba, name, why);
            if (!theirs) break;
            times[name].ours.push_back(our_seconds);
            times[name].theirs.push_back(*theirs);
        }
    const int exit_code = mitsuba.finish();
    const std::string stderr_text = trimmed(read_text(err));
    fs::remove(err);
    if (version.empty() || !why.empty()) {
        const std::string reason = exit_code == 127 ? o.python + " not found" : !stderr_text.empty() ? stderr_text : why;
        fmt::print("  mitsuba: skipped ({})\n", reason.empty() ? fmt::format("exit code {}", exit_code) : reason);
        return;
    }
    for (const auto& [name, t] : times) {
        const double ratio = t.median_ratio();
        const auto [lo, hi] = t.ratio_range();
        fmt::print("  {:<40} ours {:6.3f} s   mitsuba {} llvm_ad_rgb {:6.3f} s (best of each)   paired ratio {:5.2f}x "
                   "(median; {:.2f}-{:.2f}x) {}\n",
                   name, best_of(t.ours), version, best_of(t.theirs), ratio, lo, hi,
                   ratio <= 1.5 ? "met" : "MISSED (target <= 1.5x)");
    }
}

}  // namespace wb::cli
