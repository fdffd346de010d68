#include "validation/cli/peak_rss.h"

#include <fmt/format.h>
#include <sys/resource.h>

namespace wb::cli {

uint64_t peak_rss_bytes() {
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
    // Linux reports ru_maxrss in KiB.
    return static_cast<uint64_t>(usage.ru_maxrss) * 1024;
}

std::string peak_rss_line(uint64_t image_buffer_bytes) {
    constexpr double MiB = 1024.0 * 1024.0;
    const uint64_t peak = peak_rss_bytes();
    std::string line = fmt::format("peak RSS: {:.1f} MiB", peak / MiB);
    if (image_buffer_bytes > 0) {
        const double other = (static_cast<double>(peak) - static_cast<double>(image_buffer_bytes)) / MiB;
        line += fmt::format(" (images {:.1f} MiB + {:.1f} MiB other)", image_buffer_bytes / MiB, other);
    }
    return line;
}

}  // namespace wb::cli
