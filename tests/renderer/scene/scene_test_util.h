// Helpers for scene tests: scene files written to a fresh temporary
// directory, and checks that an input error names the expected line.
#pragma once

#include "renderer/core/log.h"
#include "renderer/scene/scene.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace wb::test {

inline std::filesystem::path temp_dir() {
    static const std::filesystem::path dir = [] {
        // One directory per process: ctest runs tests in parallel processes.
        auto d = std::filesystem::temp_directory_path() / ("warpbench-scene-tests-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

// Writes `contents` to `name` inside the temporary directory; returns its path.
inline std::string write_file(const std::string& name, const std::string& contents) {
    const std::filesystem::path path = temp_dir() / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << contents;
    return path.string();
}

inline std::string source_path(const std::string& relative) { return std::string(WARPBENCH_SOURCE_DIR) + "/" + relative; }

// Runs f, expecting an InputError whose message contains `substring` and
// whose line is `line` (0: any line); returns the file it names.
template <typename F>
std::string expect_input_error(F&& f, const std::string& substring, int line = 0) {
    try {
        f();
        ADD_FAILURE() << "expected an InputError containing '" << substring << "'";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(substring), std::string::npos) << "message: " << e.what();
        if (line > 0) EXPECT_EQ(e.line(), line) << "message: " << e.what();
        return e.file();
    }
    return {};
}

// How far expect_scene_error takes a scene file.
enum class SceneStage { Parse, Build };

// Writes `xml` to `name` in the temporary directory, parses it (and builds
// the scene), and expects an InputError naming that file, containing
// `substring`, on line `line` (0: any line).
inline void expect_scene_error(const std::string& name, const std::string& xml, const std::string& substring, int line,
                               SceneStage stage = SceneStage::Build, const SceneDefines& defines = {}) {
    const std::string path = write_file(name, xml);
    const std::string named = expect_input_error(
        [&] {
            if (stage == SceneStage::Parse) parse_scene_file(path, defines);
            else load_scene(path, defines);
        },
        substring, line);
    EXPECT_EQ(named, path) << "the error must name the scene file";
}

// Collects warnings for the lifetime of the object.
class WarningCapture {
public:
    WarningCapture() {
        set_warning_sink([this](const std::string& m) { messages.push_back(m); });
    }
    ~WarningCapture() { set_warning_sink(nullptr); }
    bool contains(const std::string& substring) const {
        for (const auto& m : messages)
            if (m.find(substring) != std::string::npos) return true;
        return false;
    }
    std::vector<std::string> messages;
};

}  // namespace wb::test
