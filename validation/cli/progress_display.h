// Progress of a long job on stderr: on a terminal a bar with the elapsed
// time and an ETA, redrawn in place at most ten times a second; otherwise
// (logs, CI) one plain line per 10 %.
#pragma once

#include <chrono>
#include <string>

namespace wb::cli {

class ProgressDisplay {
public:
    explicit ProgressDisplay(std::string label);
    ~ProgressDisplay();  // ends the bar's line

    // fraction in [0, 1]; calls must be serialised by the caller.
    void update(double fraction);

private:
    void draw_bar(double fraction, double elapsed);

    std::string label_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_, last_draw_;
    int last_decile_ = 0;
    bool drawn_ = false;
};

}  // namespace wb::cli
