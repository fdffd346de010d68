#include "renderer/core/log.h"

#include <cstdio>
#include <mutex>

namespace wb {
namespace {
std::mutex sink_mutex;
WarningSink current_sink;
}  // namespace

void set_warning_sink(WarningSink sink) {
    std::lock_guard lock(sink_mutex);
    current_sink = std::move(sink);
}

void warn(const std::string& message) {
    std::lock_guard lock(sink_mutex);
    if (current_sink) {
        current_sink(message);
        return;
    }
    std::fprintf(stderr, "warning: %s\n", message.c_str());
}

}  // namespace wb
