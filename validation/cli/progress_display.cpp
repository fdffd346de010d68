#include "validation/cli/progress_display.h"

#include <fmt/format.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace wb::cli {
namespace {

std::string format_duration(double seconds) {
    const auto s = static_cast<long>(std::lround(seconds));
    if (s < 60) return fmt::format("{}s", s);
    if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
    return fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60);
}

}  // namespace

ProgressDisplay::ProgressDisplay(std::string label)
    : label_(std::move(label)), terminal_(isatty(fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()) {}

ProgressDisplay::~ProgressDisplay() {
    if (drawn_) std::fputc('\n', stderr);
}

void ProgressDisplay::update(double fraction) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (!terminal_) {
        const int decile = static_cast<int>(std::floor(fraction * 10 + 1e-9));
        for (; last_decile_ < decile; ++last_decile_)
            std::fprintf(stderr, "%s: %d%% (%s)\n", label_.c_str(), (last_decile_ + 1) * 10, format_duration(elapsed).c_str());
        return;
    }
    if (drawn_ && fraction < 1.0 && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    draw_bar(fraction, elapsed);
}

void ProgressDisplay::draw_bar(double fraction, double elapsed) {
    constexpr int width = 40;
    const int filled = static_cast<int>(fraction * width);
    const std::string bar = std::string(static_cast<size_t>(filled), '#') + std::string(static_cast<size_t>(width - filled), '.');
    const std::string eta = fraction > 0 ? format_duration(elapsed * (1 - fraction) / fraction) : "?";
    std::fprintf(stderr, "\r%s [%s] %3d%%  %s elapsed, ETA %s  ", label_.c_str(), bar.c_str(),
                 static_cast<int>(fraction * 100), format_duration(elapsed).c_str(), eta.c_str());
    std::fflush(stderr);
    drawn_ = true;
}

}  // namespace wb::cli
