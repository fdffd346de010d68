#include "app/core/settings.h"

#include "renderer/core/log.h"

#include <cstdlib>
#include <fstream>

namespace wb::gui {

namespace fs = std::filesystem;

fs::path Settings::directory() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return fs::path(xdg) / "warpbench";
    if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".config" / "warpbench";
    return fs::path(".warpbench");
}

void Settings::load() {
    const fs::path file = directory() / "gui.json";
    std::ifstream in(file);
    if (!in) return;
    try {
        data_ = nlohmann::json::parse(in);
        if (!data_.is_object()) data_ = nlohmann::json::object();
    } catch (const nlohmann::json::exception& e) {
        warn("{}: ignoring unreadable settings ({})", file.string(), e.what());
        data_ = nlohmann::json::object();
    }
}

void Settings::save() const {
    std::error_code ec;
    fs::create_directories(directory(), ec);
    const fs::path file = directory() / "gui.json";
    const fs::path temp = file.string() + ".tmp";
    {
        std::ofstream out(temp);
        if (!out) return;
        out << data_.dump(2) << "\n";
    }
    fs::rename(temp, file, ec);
}

void Settings::reset() {
    std::error_code ec;
    fs::remove(directory() / "gui.json", ec);
    fs::remove(directory() / "imgui.ini", ec);
}

}  // namespace wb::gui
