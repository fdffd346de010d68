#include "app/core/plugin_watcher.h"

#include "renderer/core/log.h"
#include "renderer/plugins/plugin_registry.h"
#include "validation/checks/plugin_suite.h"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <ctime>

namespace wb::gui {
namespace {

constexpr auto PollInterval = std::chrono::milliseconds(250);

std::string clock_time() {
    const std::time_t now = std::time(nullptr);
    return fmt::format("{:%H:%M:%S}", fmt::localtime(now));
}

}  // namespace

PluginWatcher::PluginWatcher(std::vector<std::string> paths) {
    for (std::string& path : paths) {
        checks::load_plugin_for_checks(path);
        const Stamp s = stamp_of(path);
        files_.push_back({load_plugin(path)->path(), s, s});
    }
}

PluginWatcher::Stamp PluginWatcher::stamp_of(const std::string& path) {
    std::error_code ec;
    Stamp s;
    s.time = std::filesystem::last_write_time(path, ec);
    s.size = ec ? 0 : std::filesystem::file_size(path, ec);
    return s;
}

bool PluginWatcher::poll() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_poll_ < PollInterval) return false;
    last_poll_ = now;
    bool reloaded = false;
    for (File& f : files_) {
        const Stamp s = stamp_of(f.path);
        // Reload once the file is the same at two polls in a row: a build
        // still writing it changes its size or time in between.
        if (s == f.loaded || s.size == 0) continue;
        if (!(s == f.seen)) {
            f.seen = s;
            continue;
        }
        reload(f);
        f.loaded = s;
        reloaded |= !failed_;
    }
    return reloaded;
}

void PluginWatcher::reload(File& file) {
    const std::string name = std::filesystem::path(file.path).filename().string();
    try {
        reload_plugin(file.path, checks::is_builtin_warp);
        status_ = fmt::format("reloaded {} at {}", name, clock_time());
        failed_ = false;
    } catch (const std::exception& e) {
        status_ = fmt::format("{} at {}: the new build does not load, the previous one stays: {}", name, clock_time(),
                              e.what());
        failed_ = true;
    }
}

}  // namespace wb::gui
