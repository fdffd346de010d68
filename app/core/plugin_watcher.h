// Live reload of plugin libraries: each frame the GUI asks whether a watched
// file changed. A changed file is reloaded once it has stopped changing (the
// build finished writing it): the new build is loaded from a private copy
// (renderer/plugins/plugin_library.h) and checked first, and only then
// replaces the old one; if it does not load, the old one stays and the
// status says why.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace wb::gui {

class PluginWatcher {
public:
    // Loads every library (an InputError for a bad one, at start-up).
    explicit PluginWatcher(std::vector<std::string> paths);

    // True when a library was reloaded (views must recompute).
    bool poll();
    // "reloaded brdf.so at 15:20:31", or why the last reload failed; empty
    // before any reload.
    const std::string& status() const { return status_; }
    bool failed() const { return failed_; }
    bool empty() const { return files_.empty(); }

private:
    struct Stamp {
        std::filesystem::file_time_type time{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    struct File {
        std::string path;
        Stamp loaded, seen;
    };
    static Stamp stamp_of(const std::string& path);
    void reload(File& file);

    std::vector<File> files_;
    std::chrono::steady_clock::time_point last_poll_{};
    std::string status_;
    bool failed_ = false;
};

}  // namespace wb::gui
