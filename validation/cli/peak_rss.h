// Peak resident memory of this process, for `warpbench bench`: every bench
// subcommand ends with peak_rss_line() so memory regressions show up next to
// the timings.
#pragma once

#include <cstdint>
#include <string>

namespace wb::cli {

// The largest resident set size the process has had so far (getrusage
// ru_maxrss), in bytes.
uint64_t peak_rss_bytes();

// "peak RSS: 123.4 MiB", plus " (images 12.0 MiB + 111.4 MiB other)" when
// the bytes held by image buffers are known, which makes the budget "image
// buffers plus 64 MiB" checkable at a glance.
std::string peak_rss_line(uint64_t image_buffer_bytes = 0);

}  // namespace wb::cli
