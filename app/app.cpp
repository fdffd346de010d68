#include "app/app.h"

#include "app/core/isolated_job.h"
#include "app/core/screenshot.h"
#include "app/gl/gl.h"
#include "app/views/views.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <filesystem>
#include <optional>
#include <vector>

namespace wb::gui {

namespace {

std::string glfw_error;

void on_glfw_error(int, const char* description) { glfw_error = description; }

// DejaVu Sans (Debian's fonts-dejavu-core) reads better than ImGui's bitmap
// font; Greek for θ, φ, α, χ. Falls back to the built-in font.
void load_font() {
    const char* path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (!std::filesystem::exists(path)) return;
    static ImVector<ImWchar> ranges;
    ImFontGlyphRangesBuilder builder;
    builder.AddRanges(ImGui::GetIO().Fonts->GetGlyphRangesDefault());
    static const ImWchar extra[] = {0x0100, 0x017F, 0x0370, 0x03FF, 0x2000, 0x206F, 0x2070, 0x209F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0x2264, 0x2265, 0};
    builder.AddRanges(extra);
    builder.BuildRanges(&ranges);
    ImGui::GetIO().Fonts->AddFontFromFileTTF(path, 15.0f, nullptr, ranges.Data);
}

constexpr float SidebarWidth = 330.0f;

}  // namespace

Application::Application(const GuiOptions& options) {
    workbench_.options = options;
    if (options.reset_settings) Settings::reset();
    if (!workbench_.unattended()) settings_.load();
    // Plugins first: a bad one is an input error before any window opens.
    workbench_.plugins = std::make_unique<PluginWatcher>(options.plugins);
    configure_isolation(!options.no_isolate, options.plugin_timeout);

    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) throw NoDisplayError(glfw_error.empty() ? "cannot initialise GLFW" : glfw_error);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    int width = options.width, height = options.height;
    if (!workbench_.unattended() && options.width == 1280 && options.height == 800) {
        width = setting_or(settings_.data(), "window_width", width);
        height = setting_or(settings_.data(), "window_height", height);
    }
    if (workbench_.unattended()) glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, "Warpbench", nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw NoDisplayError("cannot create an OpenGL 3.3 core window: " + glfw_error);
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(workbench_.unattended() ? 0 : 1);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    static std::string ini;
    ini = settings_.imgui_ini_path();
    ImGui::GetIO().IniFilename = workbench_.unattended() ? nullptr : ini.c_str();
    if (!workbench_.unattended()) std::filesystem::create_directories(Settings::directory());
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 0;
    ImGui::GetStyle().FrameRounding = 3;
    load_font();
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    workbench_.programs.create();
    workbench_.show_view = [this](const std::string& name) { show_view(name); };
    workbench_.selection.load(settings_.data().value("selection", nlohmann::json::object()));
    workbench_.selection.apply(options.selection);
    create_views();

    const std::string initial = !options.view.empty() ? options.view : setting_or<std::string>(settings_.data(), "view", "explorer");
    show_view(initial);
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        auto* app = static_cast<Application*>(glfwGetWindowUserPointer(w));
        app->on_drop(count, paths);
    });
}

Application::~Application() {
    if (!workbench_.unattended()) save_settings();
    views_.clear();
    workbench_.programs.destroy();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void Application::create_views() {
    views_ = make_views(workbench_);
    for (auto& v : views_) v->load_settings(settings_.data().value(v->name(), nlohmann::json::object()));
}

void Application::show_view(const std::string& name) {
    for (std::size_t i = 0; i < views_.size(); ++i)
        if (name == views_[i]->name()) requested_view_ = static_cast<int>(i);
}

void Application::on_drop(int count, const char** paths) {
    std::vector<std::string> files(paths, paths + count);
    views_[static_cast<std::size_t>(active_view_)]->on_drop(files);
}

bool Application::any_view_busy() const {
    for (const auto& v : views_)
        if (v->busy()) return true;
    return false;
}

void Application::save_settings() {
    auto& data = settings_.data();
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    data["window_width"] = w;
    data["window_height"] = h;
    data["view"] = views_[static_cast<std::size_t>(active_view_)]->name();
    workbench_.selection.save(data["selection"]);
    for (const auto& v : views_) {
        nlohmann::json j = nlohmann::json::object();
        v->save_settings(j);
        data[v->name()] = j;
    }
    settings_.save();
}

void Application::draw_frame() {
    // A rebuilt plugin is reloaded before the views look at the selection;
    // the selection (names and parameters) is kept and every view recomputes.
    if (workbench_.plugins->poll()) workbench_.selection.touch();
    for (auto& v : views_) v->update();
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->WorkPos);
    ImGui::SetNextWindowSize(viewport->WorkSize);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 6));
    ImGui::Begin("Warpbench", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    ImGui::PopStyleVar();

    ImGui::BeginChild("sidebar", ImVec2(SidebarWidth, 0), true);
    ImGui::TextColored(ImVec4(0.55f, 0.8f, 1.0f, 1.0f), "Warpbench");
    ImGui::SameLine();
    ImGui::TextDisabled("— is my sampling code right?");
    if (const std::string& status = workbench_.plugins->status(); !status.empty())
        ImGui::TextColored(workbench_.plugins->failed() ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.5f, 0.9f, 0.5f, 1.0f),
                           "%s", status.c_str());
    ImGui::Separator();
    views_[static_cast<std::size_t>(active_view_)]->draw_sidebar();
    ImGui::EndChild();
    ImGui::SameLine();

    ImGui::BeginChild("main", ImVec2(0, 0), false);
    if (ImGui::BeginTabBar("views")) {
        for (std::size_t i = 0; i < views_.size(); ++i) {
            const ImGuiTabItemFlags flags = requested_view_ == static_cast<int>(i) ? ImGuiTabItemFlags_SetSelected : 0;
            if (ImGui::BeginTabItem(views_[i]->title(), nullptr, flags)) {
                active_view_ = static_cast<int>(i);
                views_[i]->draw_content(ImGui::GetContentRegionAvail());
                ImGui::EndTabItem();
            }
        }
        requested_view_ = -1;
        ImGui::EndTabBar();
    }
    ImGui::EndChild();
    ImGui::End();
}

// Frame times while the explorer orbits, for docs/gui.md: glFinish before
// the clock is read so that the GPU's (llvmpipe's) work is counted.
class FrameTimer {
public:
    explicit FrameTimer(double seconds) : duration_(seconds) {}
    // Returns true once `seconds` have been measured.
    bool frame_done() {
        glFinish();
        const auto now = Clock::now();
        if (started_) frames_.push_back(std::chrono::duration<double>(now - last_).count());
        started_ = true;
        last_ = now;
        double total = 0;
        for (double f : frames_) total += f;
        return total >= duration_;
    }
    void print(std::size_t points) const {
        std::vector<double> sorted = frames_;
        std::sort(sorted.begin(), sorted.end());
        double total = 0;
        for (double f : frames_) total += f;
        fmt::print("explorer: {} points, {} frames in {:.2f} s: {:.1f} fps (median frame {:.1f} ms, 95th percentile {:.1f} ms)\n",
                   points, frames_.size(), total, static_cast<double>(frames_.size()) / total,
                   1e3 * sorted[sorted.size() / 2], 1e3 * sorted[sorted.size() * 95 / 100]);
    }

private:
    using Clock = std::chrono::steady_clock;
    double duration_;
    bool started_ = false;
    Clock::time_point last_;
    std::vector<double> frames_;
};

int Application::run() {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const bool screenshot = workbench_.screenshot_mode();
    const bool unattended = workbench_.unattended();
    std::optional<FrameTimer> timer;
    std::optional<Clock::time_point> refill_start;
    int idle_frames = 0;
    while (!glfwWindowShouldClose(window_)) {
        if (unattended || any_view_busy()) glfwPollEvents();
        else glfwWaitEventsTimeout(0.1);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        // Unattended runs must not depend on where Xvfb's pointer happens to
        // be (it sits over the panels and would open tooltips).
        if (unattended) ImGui::GetIO().MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
        ImGui::NewFrame();
        Regions::instance().clear();
        draw_frame();
        ImGui::Render();
        int width = 0, height = 0;
        glfwGetFramebufferSize(window_, &width, &height);
        glViewport(0, 0, width, height);
        glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        // Frames only count once the background work has finished, and the
        // first few are needed anyway for ImGui's layout to settle.
        idle_frames = any_view_busy() ? 0 : idle_frames + 1;
        if (screenshot && idle_frames >= std::max(workbench_.options.frames, 2)) {
            write_back_buffer_png(workbench_.options.screenshot, width, height);
            if (!workbench_.options.regions.empty()) Regions::instance().write(workbench_.options.regions);
            fmt::print("wrote {} ({}x{})\n", workbench_.options.screenshot, width, height);
            return 0;
        }
        if (workbench_.options.measure_fps > 0 && (timer || (idle_frames >= 3 && workbench_.explorer_points > 0))) {
            if (!timer) {
                timer.emplace(workbench_.options.measure_fps);
                workbench_.orbit = true;
            }
            if (!refill_start && timer->frame_done()) {
                timer->print(workbench_.explorer_points);
                // Then: how long the whole cloud takes to fill in once the camera stops.
                workbench_.orbit = false;
                refill_start = Clock::now();
            } else if (refill_start && !any_view_busy()) {
                fmt::print("explorer: all points drawn {:.2f} s after the camera stopped\n",
                           std::chrono::duration<double>(Clock::now() - *refill_start).count());
                return 0;
            }
        }
        if (unattended && !timer && Clock::now() - start > std::chrono::minutes(5)) {
            fmt::print(stderr, "warpbench-gui: background work did not finish within 5 minutes\n");
            return 1;
        }
        glfwSwapBuffers(window_);
    }
    return 0;
}

}  // namespace wb::gui
