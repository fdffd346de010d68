#include "validation/cli/load_average.h"

#include <fmt/format.h>

#include <fstream>

namespace wb::cli {

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    double one = 0, five = 0, fifteen = 0;
    if (!(in >> one >> five >> fifteen)) return "unknown";
    return fmt::format("{:.2f} {:.2f} {:.2f} (1, 5, 15 min)", one, five, fifteen);
}

}  // namespace wb::cli
