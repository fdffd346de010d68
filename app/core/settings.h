// Settings that persist between runs: a small JSON file (selection, view,
// view options) and ImGui's own imgui.ini (window layout), both in
// $XDG_CONFIG_HOME/warpbench or ~/.config/warpbench.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace wb::gui {

class Settings {
public:
    // Directory of the settings files (created on save).
    static std::filesystem::path directory();

    // Reads gui.json; a missing or malformed file yields empty settings
    // (a malformed one is reported as a warning).
    void load();
    // Writes gui.json via a temporary file and rename.
    void save() const;
    // Deletes gui.json and imgui.ini.
    static void reset();

    std::string imgui_ini_path() const { return (directory() / "imgui.ini").string(); }

    nlohmann::json& data() { return data_; }
    const nlohmann::json& data() const { return data_; }

private:
    nlohmann::json data_ = nlohmann::json::object();
};

// Value at `key` of `j` if present and convertible, else `fallback`.
template <typename T>
T setting_or(const nlohmann::json& j, const char* key, const T& fallback) {
    if (!j.is_object() || !j.contains(key)) return fallback;
    try {
        return j.at(key).get<T>();
    } catch (const nlohmann::json::exception&) {
        return fallback;
    }
}

}  // namespace wb::gui
