#include "gui_runner.h"

#include <fmt/format.h>
#include <stb_image.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

namespace wb::test {

namespace fs = std::filesystem;

Rect Screenshot::region(const std::string& name) const {
    if (!regions.contains(name)) return {};
    const auto& r = regions.at(name);
    return {static_cast<int>(std::lround(r.at("x").get<double>())), static_cast<int>(std::lround(r.at("y").get<double>())),
            static_cast<int>(r.at("width").get<double>()), static_cast<int>(r.at("height").get<double>())};
}

double Screenshot::variance(const Rect& r) const {
    double sum[3] = {}, sum2[3] = {};
    double n = 0;
    for (int y = r.y; y < r.y + r.height && y < height; ++y)
        for (int x = r.x; x < r.x + r.width && x < width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const double v = rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c];
                sum[c] += v;
                sum2[c] += v * v;
            }
            n += 1;
        }
    if (n == 0) return 0;
    double var = 0;
    for (int c = 0; c < 3; ++c) var += sum2[c] / n - (sum[c] / n) * (sum[c] / n);
    return var / 3;
}

std::array<double, 3> Screenshot::mean_color(const Rect& r) const {
    std::array<double, 3> sum{};
    double n = 0;
    for (int y = r.y; y < r.y + r.height && y < height; ++y)
        for (int x = r.x; x < r.x + r.width && x < width; ++x, n += 1)
            for (int c = 0; c < 3; ++c) sum[c] += rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c];
    for (auto& s : sum) s = n > 0 ? s / n : 0;
    return sum;
}

double Screenshot::mean_abs_difference(const Rect& a, const Rect& b) const {
    const int w = std::min(a.width, b.width), h = std::min(a.height, b.height);
    double sum = 0, n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c, n += 1) {
                const auto pa = rgb[(static_cast<std::size_t>(a.y + y) * width + a.x + x) * 3 + c];
                const auto pb = rgb[(static_cast<std::size_t>(b.y + y) * width + b.x + x) * 3 + c];
                sum += std::abs(static_cast<double>(pa) - pb);
            }
    return n > 0 ? sum / n : 0;
}

static fs::path test_directory() {
    const fs::path dir = fs::temp_directory_path() / fmt::format("warpbench-gui-test-{}", ::getpid());
    fs::create_directories(dir);
    return dir;
}

CommandResult run_command(const std::string& command) {
    static int counter = 0;
    const fs::path log = test_directory() / fmt::format("command-{}.log", counter++);
    const int status = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(log);
    r.output.assign(std::istreambuf_iterator<char>(in), {});
    return r;
}

Screenshot take_screenshot(const std::string& name, const std::string& arguments) {
    const fs::path dir = test_directory();
    const fs::path png = dir / (name + ".png"), regions = dir / (name + ".json");
    fs::remove(png);
    // A private config directory: screenshots must not depend on, or touch,
    // the user's settings.
    const std::string command =
        fmt::format("XDG_CONFIG_HOME='{}' '{}' -a -s '-screen 0 1280x800x24' '{}' --screenshot '{}' --regions '{}' {}",
                    (dir / "config").string(), XVFB_RUN, WARPBENCH_GUI, png.string(), regions.string(), arguments);
    Screenshot s;
    const CommandResult run = run_command(command);
    s.exit_code = run.exit_code;
    s.output = run.output;
    int channels = 0;
    if (unsigned char* data = stbi_load(png.c_str(), &s.width, &s.height, &channels, 3)) {
        s.rgb.assign(data, data + static_cast<std::size_t>(s.width) * s.height * 3);
        stbi_image_free(data);
    }
    if (std::ifstream r(regions); r) s.regions = nlohmann::json::parse(r, nullptr, false);
    return s;
}

}  // namespace wb::test
