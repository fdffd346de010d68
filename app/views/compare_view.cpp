// Compare: two images (a reference A and a test image B) side by side, split
// by a slider, flickering, or as an error map (E, AE, SE, RAE, RSE) in false
// colour; exposure and gamma; zoom and pan shared by both panels; a pixel
// inspector.
#include "app/core/background_job.h"
#include "app/core/image_file.h"
#include "app/core/screenshot.h"
#include "app/core/settings.h"
#include "app/gl/render_target.h"
#include "app/gl/texture.h"
#include "app/views/views.h"
#include "app/widgets/heatmap.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace wb::gui {

namespace {

enum class CompareMode : int { SideBySide, Split, Flicker, Error };
const char* const MetricNames[] = {"E  (B − A)", "AE  |B − A|", "SE  (B − A)²", "RAE  |B − A| / (A + 0.01)",
                                   "RSE  (B − A)² / (A² + 0.01)"};
constexpr int MetricCount = 5;

struct ImagePair {
    LinearImage a, b;
    // Mean over pixels and channels, and the 99th percentile of the
    // luminance (the automatic false-colour range), per metric.
    std::array<double, MetricCount> mean{}, p99{};
    bool same_size = false;
};

float luminance(const float* c) { return 0.212671f * c[0] + 0.715160f * c[1] + 0.072169f * c[2]; }

// The per-pixel error, exactly as image.frag.glsl computes it for display.
void pixel_error(int metric, const float* a, const float* b, float* out) {
    for (int c = 0; c < 3; ++c) {
        const float e = b[c] - a[c];
        out[c] = metric == 0 ? e : metric == 1 ? std::abs(e) : metric == 2 ? e * e
                 : metric == 3 ? std::abs(e) / (std::abs(a[c]) + 0.01f) : e * e / (a[c] * a[c] + 0.01f);
    }
}

ImagePair load_pair(const std::string& path_a, const std::string& path_b, JobControl& control) {
    ImagePair p{load_linear_image(path_a), load_linear_image(path_b), {}, {}, false};
    p.same_size = p.a.width == p.b.width && p.a.height == p.b.height;
    if (!p.same_size) return p;
    const std::size_t pixels = static_cast<std::size_t>(p.a.width) * p.a.height;
    std::vector<float> lum(pixels);
    for (int m = 0; m < MetricCount && !control.cancelled(); ++m) {
        double sum = 0;
        for (std::size_t i = 0; i < pixels; ++i) {
            float e[3];
            pixel_error(m, &p.a.rgb[i * 3], &p.b.rgb[i * 3], e);
            sum += e[0] + e[1] + e[2];
            lum[i] = std::abs(luminance(e));
        }
        p.mean[static_cast<std::size_t>(m)] = sum / (3.0 * static_cast<double>(pixels));
        std::nth_element(lum.begin(), lum.begin() + static_cast<std::ptrdiff_t>(pixels * 99 / 100), lum.end());
        p.p99[static_cast<std::size_t>(m)] = lum[pixels * 99 / 100];
        control.set_progress((m + 1.0) / MetricCount);
    }
    return p;
}

class CompareView final : public View {
public:
    explicit CompareView(Workbench& wb) : wb_(wb) {
        if (wb.options.images.size() == 2) {
            path_a_ = wb.options.images[0];
            path_b_ = wb.options.images[1];
            load();
        }
        apply_mode_option();
    }
    const char* title() const override { return "Compare"; }
    const char* name() const override { return "compare"; }
    bool busy() const override { return job_.running() || pending_; }

    void on_drop(const std::vector<std::string>& files) override {
        if (files.size() >= 2) {
            path_a_ = files[0];
            path_b_ = files[1];
        } else if (files.size() == 1) {
            (path_a_.empty() || !path_b_.empty() ? path_a_ : path_b_) = files[0];
            if (path_a_ == files[0]) path_b_.clear();
        }
        if (!path_a_.empty() && !path_b_.empty()) load();
    }

    void draw_sidebar() override {
        ImGui::PushItemWidth(-70);
        ImGui::InputText("A (ref)", path_a_buffer(), 1024);
        ImGui::InputText("B (test)", path_b_buffer(), 1024);
        ImGui::PopItemWidth();
        if (ImGui::Button("load")) {
            path_a_ = edit_a_;
            path_b_ = edit_b_;
            load();
        }
        ImGui::SameLine();
        ImGui::TextDisabled("or drop two files on the window");
        ImGui::Separator();
        int mode = static_cast<int>(mode_);
        ImGui::RadioButton("side by side", &mode, 0);
        ImGui::SameLine();
        ImGui::RadioButton("split", &mode, 1);
        ImGui::RadioButton("flicker", &mode, 2);
        ImGui::SameLine();
        ImGui::RadioButton("error", &mode, 3);
        mode_ = static_cast<CompareMode>(mode);
        ImGui::PushItemWidth(-90);
        if (mode_ == CompareMode::Split) ImGui::SliderFloat("split", &split_, 0.0f, 1.0f);
        if (mode_ == CompareMode::Error) {
            ImGui::Combo("metric", &metric_, MetricNames, MetricCount);
            const char* maps[] = {"magma", "turbo"};
            ImGui::Combo("false colour", &false_color_, maps, 2);
            ImGui::Checkbox("auto range (99th percentile)", &auto_range_);
            if (!auto_range_) log_range_slider();
        }
        ImGui::SliderFloat("exposure", &exposure_, -10.0f, 10.0f, "%+.1f stops");
        ImGui::SliderFloat("gamma", &gamma_, 1.0f, 3.0f, "%.2f");
        ImGui::SliderFloat("zoom", &zoom_, 0.25f, 64.0f, "%.2f×", ImGuiSliderFlags_Logarithmic);
        ImGui::PopItemWidth();
        if (ImGui::Button("fit")) {
            zoom_ = 1;
            center_ = {0.5f, 0.5f};
        }
        ImGui::TextDisabled("wheel: zoom, drag: pan (both panels)");
        draw_metric_table();
    }

    void update() override { collect(); }

    void draw_content(const ImVec2& size) override {
        if (job_.running()) ImGui::ProgressBar(static_cast<float>(job_.progress()), ImVec2(240, 0), "loading…");
        if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", error_.c_str());
        if (!pair_) {
            ImGui::TextWrapped("Open two images (EXR or PNG) in the side panel, drop them on the window, or start with "
                               "--images A B. A is the reference.");
            return;
        }
        const float inspector = 70;
        const ImVec2 area(size.x, size.y - inspector - ImGui::GetCursorPosY() + ImGui::GetCursorStartPos().y);
        hover_.reset();
        if (mode_ == CompareMode::SideBySide) {
            const ImVec2 half((area.x - 8) / 2, area.y);
            draw_panel(0, 0, half, "compare.a", "A: " + pair_->a.path);
            ImGui::SameLine(0, 8);
            draw_panel(1, 1, half, "compare.b", "B: " + pair_->b.path);
        } else {
            const bool error_mode = mode_ == CompareMode::Error && pair_->same_size;
            const int shader_mode = mode_ == CompareMode::Split ? 2
                                    : mode_ == CompareMode::Flicker ? (std::fmod(ImGui::GetTime(), 1.0) < 0.5 ? 0 : 1)
                                    : error_mode ? 3 : 0;
            const ImVec2 panel(error_mode ? area.x - 90 : area.x, area.y);
            draw_panel(0, shader_mode, panel, "compare.image", caption(shader_mode));
            if (error_mode) {
                ImGui::SameLine(0, 6);
                const float hi = range_hi(), lo = metric_ == 0 ? -hi : 0.0f;
                draw_color_bar(wb_.programs, bar_, lo, hi, colormap(), panel.y - 20, "%.3g");
            }
        }
        draw_inspector();
    }

    void load_settings(const nlohmann::json& j) override {
        mode_ = static_cast<CompareMode>(setting_or(j, "mode", 0));
        apply_mode_option();
        metric_ = std::clamp(setting_or(j, "metric", 1), 0, MetricCount - 1);
        false_color_ = setting_or(j, "false_color", 0);
        exposure_ = setting_or(j, "exposure", 0.0f);
        gamma_ = setting_or(j, "gamma", 2.2f);
        if (wb_.options.images.empty()) {
            path_a_ = setting_or<std::string>(j, "a", "");
            path_b_ = setting_or<std::string>(j, "b", "");
            if (!path_a_.empty() && !path_b_.empty() && !wb_.screenshot_mode()) load();
        }
    }
    void save_settings(nlohmann::json& j) const override {
        j = {{"mode", static_cast<int>(mode_)}, {"metric", metric_}, {"false_color", false_color_},
             {"exposure", exposure_},          {"gamma", gamma_},   {"a", path_a_},
             {"b", path_b_}};
    }

private:
    void apply_mode_option() {
        const std::string& m = wb_.options.compare_mode;
        if (m == "side") mode_ = CompareMode::SideBySide;
        if (m == "split") mode_ = CompareMode::Split;
        if (m == "flicker") mode_ = CompareMode::Flicker;
        if (m == "error") mode_ = CompareMode::Error;
    }

    char* path_a_buffer() { return buffer(edit_a_, path_a_, buffer_a_); }
    char* path_b_buffer() { return buffer(edit_b_, path_b_, buffer_b_); }
    // ImGui edits a char buffer; keep it in sync with the loaded path.
    static char* buffer(std::string& edit, const std::string& path, std::array<char, 1024>& storage) {
        if (edit != std::string(storage.data())) edit = storage.data();
        if (edit.empty() && !path.empty()) {
            std::snprintf(storage.data(), storage.size(), "%s", path.c_str());
            edit = path;
        }
        return storage.data();
    }

    void load() {
        error_.clear();
        const std::string a = path_a_, b = path_b_;
        std::snprintf(buffer_a_.data(), buffer_a_.size(), "%s", a.c_str());
        std::snprintf(buffer_b_.data(), buffer_b_.size(), "%s", b.c_str());
        edit_a_ = a;
        edit_b_ = b;
        job_.start([a, b](JobControl& c) { return load_pair(a, b, c); });
        pending_ = true;
    }

    void collect() {
        if (auto p = job_.take()) {
            pending_ = false;
            texture_a_.upload_float(p->a.width, p->a.height, 3, p->a.rgb.data());
            texture_b_.upload_float(p->b.width, p->b.height, 3, p->b.rgb.data());
            pair_ = std::move(*p);
            if (!pair_->same_size)
                error_ = fmt::format("The images differ in size ({}×{} vs {}×{}): no error metrics.", pair_->a.width,
                                     pair_->a.height, pair_->b.width, pair_->b.height);
        } else if (pending_ && !job_.running()) {
            pending_ = false;
            error_ = job_.last_error();
        }
    }

    int colormap() const { return metric_ == 0 ? Diverging : false_color_ == 1 ? Turbo : Magma; }
    float range_hi() const {
        if (!auto_range_ || !pair_) return manual_range_;
        return std::max(static_cast<float>(pair_->p99[static_cast<std::size_t>(metric_)]), 1e-6f);
    }

    void log_range_slider() {
        ImGui::SliderFloat("range", &manual_range_, 1e-4f, 100.0f, "%.4g", ImGuiSliderFlags_Logarithmic);
    }

    std::string caption(int shader_mode) const {
        if (shader_mode == 2) return "split: A (left) | B (right)";
        if (shader_mode == 3) return std::string("error ") + MetricNames[metric_];
        return shader_mode == 0 ? "A: " + pair_->a.path : "B: " + pair_->b.path;
    }

    // Image rectangle shown: zoom 1 fits the image, centre_ in image uv.
    void view_transform(const ImVec2& panel, Eigen::Vector2f& offset, Eigen::Vector2f& scale) const {
        const float w = static_cast<float>(pair_->a.width), h = static_cast<float>(pair_->a.height);
        const float pixels_per_texel = std::min(panel.x / w, panel.y / h) * zoom_;
        scale = Eigen::Vector2f(panel.x / pixels_per_texel / w, panel.y / pixels_per_texel / h);
        offset = center_ - scale / 2;
    }

    void draw_panel(int index, int shader_mode, const ImVec2& size, const char* region, const std::string& label) {
        ImGui::BeginGroup();
        ImGui::TextUnformatted(label.c_str());
        const ImVec2 panel(size.x, size.y - ImGui::GetTextLineHeightWithSpacing());
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const float clear[4] = {0.1f, 0.1f, 0.11f, 1};
        RenderTarget& target = targets_[index];
        target.begin(static_cast<int>(panel.x), static_cast<int>(panel.y), clear);
        Eigen::Vector2f offset, scale;
        view_transform(panel, offset, scale);
        const ShaderProgram& p = *wb_.programs.image;
        p.use();
        texture_a_.bind(0);
        texture_b_.bind(1);
        p.set("image_a", 0);
        p.set("image_b", 1);
        p.set("mode", shader_mode);
        p.set("split_x", split_);
        p.set("metric", metric_);
        p.set("exposure", exposure_);
        p.set("gamma", gamma_);
        p.set("false_color", shader_mode == 3 ? colormap() : -1);
        const float hi = range_hi();
        p.set("value_range", Eigen::Vector2f(metric_ == 0 ? -hi : 0.0f, hi));
        p.set("view_offset", offset);
        p.set("view_scale", scale);
        glDisable(GL_DEPTH_TEST);
        wb_.programs.draw_quad();
        target.end();
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(target.texture())), panel, ImVec2(0, 1),
                     ImVec2(1, 0));
        Regions::instance().add(region, at.x, at.y, panel.x, panel.y);
        if (ImGui::IsItemHovered()) handle_mouse(at, panel, offset, scale);
        if (shader_mode == 2) {
            const float x = at.x + ((split_ - offset.x()) / scale.x()) * panel.x;
            if (x >= at.x && x <= at.x + panel.x)
                ImGui::GetWindowDrawList()->AddLine(ImVec2(x, at.y), ImVec2(x, at.y + panel.y), IM_COL32(255, 255, 255, 200));
        }
        ImGui::EndGroup();
    }

    void handle_mouse(const ImVec2& at, const ImVec2& panel, const Eigen::Vector2f& offset, const Eigen::Vector2f& scale) {
        const ImGuiIO& io = ImGui::GetIO();
        const Eigen::Vector2f uv((io.MousePos.x - at.x) / panel.x, (io.MousePos.y - at.y) / panel.y);
        const Eigen::Vector2f p = offset + uv.cwiseProduct(scale);
        if (io.MouseWheel != 0) {
            // Zoom about the pixel under the mouse.
            const float factor = std::pow(1.25f, io.MouseWheel);
            zoom_ = std::clamp(zoom_ * factor, 0.25f, 64.0f);
            center_ = p + (center_ - p) / factor;
        }
        if (ImGui::IsMouseDragging(ImGuiMouseButton_Left))
            center_ -= Eigen::Vector2f(io.MouseDelta.x / panel.x * scale.x(), io.MouseDelta.y / panel.y * scale.y());
        const int x = static_cast<int>(std::floor(p.x() * pair_->a.width));
        const int y = static_cast<int>(std::floor(p.y() * pair_->a.height));
        if (x >= 0 && y >= 0 && x < pair_->a.width && y < pair_->a.height) hover_ = Eigen::Vector2i(x, y);
    }

    void draw_inspector() {
        ImGui::Separator();
        if (!hover_) {
            ImGui::TextDisabled("Pixel inspector: hover a pixel.");
            return;
        }
        const int x = hover_->x(), y = hover_->y();
        const std::size_t i = (static_cast<std::size_t>(y) * pair_->a.width + x) * 3;
        const float* a = &pair_->a.rgb[i];
        ImGui::Text("pixel (%d, %d)   A = (%.5g, %.5g, %.5g)", x, y, a[0], a[1], a[2]);
        if (!pair_->same_size) return;
        const float* b = &pair_->b.rgb[i];
        float e[3];
        pixel_error(metric_, a, b, e);
        ImGui::Text("                 B = (%.5g, %.5g, %.5g)   %s = (%.4g, %.4g, %.4g)", b[0], b[1], b[2],
                    MetricNames[metric_], e[0], e[1], e[2]);
    }

    void draw_metric_table() {
        if (!pair_ || !pair_->same_size) return;
        ImGui::Separator();
        ImGui::Text("Mean over pixels and channels");
        for (int m = 0; m < MetricCount; ++m)
            ImGui::Text("  %-34s %.4g", MetricNames[m], pair_->mean[static_cast<std::size_t>(m)]);
    }

    Workbench& wb_;
    std::string path_a_, path_b_, edit_a_, edit_b_;
    std::array<char, 1024> buffer_a_{}, buffer_b_{};
    BackgroundJob<ImagePair> job_;
    bool pending_ = false;
    std::optional<ImagePair> pair_;
    std::string error_;
    Texture texture_a_, texture_b_;
    RenderTarget targets_[2], bar_;
    CompareMode mode_ = CompareMode::SideBySide;
    int metric_ = 1, false_color_ = 0;
    bool auto_range_ = true;
    float manual_range_ = 0.1f, split_ = 0.5f, exposure_ = 0, gamma_ = 2.2f, zoom_ = 1;
    Eigen::Vector2f center_{0.5f, 0.5f};
    std::optional<Eigen::Vector2i> hover_;
};

}  // namespace

std::unique_ptr<View> make_compare_view(Workbench& wb) { return std::make_unique<CompareView>(wb); }

}  // namespace wb::gui
