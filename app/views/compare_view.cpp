// Compare: a reference A and a test image B side by side, split by a slider,
// flickering, or as an error map in false colour with a colour bar; exposure
// and gamma; zoom and pan shared by both panels; a pixel inspector; the case
// of a regression report opened directly. Every number and every error map
// comes from validation/compare (and a report case is judged again by
// regress::judge), exactly as `warpbench diff` and `warpbench regress`
// compute them; the shader only maps values to colours.
#include "app/core/background_job.h"
#include "app/core/image_file.h"
#include "app/core/report_file.h"
#include "app/core/screenshot.h"
#include "app/core/settings.h"
#include "app/gl/render_target.h"
#include "app/gl/texture.h"
#include "app/views/views.h"
#include "app/widgets/heatmap.h"
#include "app/widgets/verdict_banner.h"

#include "validation/compare/comparison.h"
#include "validation/compare/error_maps.h"
#include "validation/compare/false_color.h"
#include "validation/regress/runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

namespace wb::gui {

namespace {

enum class CompareMode : int { SideBySide, Split, Flicker, Error };

// The maps of the error mode: the library's five metrics, then the z-test's
// rejection map.
constexpr int MapCount = 6;
constexpr int RejectionMap = 5;

std::string map_label(int m) {
    if (m == RejectionMap) return "z-test  −log p / −log level";
    static const char* const formulas[] = {"B − A", "|B − A|", "(B − A)²", "|B − A| / (A + 0.01)",
                                           "((B − A) / (A + 0.01))²"};
    return compare::metric_name(compare::AllErrorMetrics[static_cast<std::size_t>(m)]) + "  " + formulas[m];
}

bool map_is_signed(int m) { return m != RejectionMap && compare::is_signed(compare::AllErrorMetrics[static_cast<std::size_t>(m)]); }

struct CompareRequest {
    std::string reference, test;
    std::optional<regress::CaseResult> report_case;  // as recorded in the results file
};

// Everything the view shows about a pair, computed on a worker thread.
struct LoadedPair {
    CompareRequest request;
    Image a, b;  // R, G, B of the reference and the test image
    std::string problem;  // why there are no metrics (sizes differ, ...)
    std::optional<compare::Comparison> comparison;
    std::array<Image, MapCount> maps;  // one channel each
    std::array<compare::ValueRange, MapCount> ranges{};
    std::optional<regress::CaseResult> judged;  // the report case judged again
    bool has_variance = false;  // either file has variance.R/G/B channels
    bool comparable() const { return comparison.has_value(); }
};

LoadedPair load_pair(const CompareRequest& request, JobControl& control) {
    LoadedPair p;
    p.request = request;
    // A report case may keep the variance of an image in a separate EXR.
    const regress::CaseResult* c = request.report_case ? &*request.report_case : nullptr;
    const Image reference = c && !c->reference_variance_image.empty()
                                ? compare::read_with_variance(request.reference, c->reference_variance_image)
                                : load_image_file(request.reference);
    const Image test = c && !c->test_variance_image.empty() ? compare::read_with_variance(request.test, c->test_variance_image)
                                                            : load_image_file(request.test);
    p.a = reference.select(RgbChannels);
    p.b = test.select(RgbChannels);
    control.set_progress(0.2);
    try {
        // The library's pair keeps the variance channels for the z-test.
        const compare::ImagePair pair(test, reference, request.test, request.reference);
        p.has_variance = pair.has_test_variance || pair.has_reference_variance;
        const compare::ZTestOptions thresholds = request.report_case ? request.report_case->thresholds : compare::ZTestOptions{};
        p.comparison = compare::compare(pair, thresholds);
        if (request.report_case) {
            p.judged = *request.report_case;
            regress::judge(pair, *p.judged);
        }
        for (int m = 0; m < RejectionMap && !control.cancelled(); ++m) {
            p.maps[static_cast<std::size_t>(m)] = compare::error_map(pair, compare::AllErrorMetrics[static_cast<std::size_t>(m)]);
            p.ranges[static_cast<std::size_t>(m)] = compare::robust_range(p.maps[static_cast<std::size_t>(m)], map_is_signed(m));
            control.set_progress(0.3 + 0.7 * (m + 1) / MapCount);
        }
        p.maps[RejectionMap] = compare::rejection_map(p.comparison->z_test);
        // As in the report: 1 is the rejection threshold, brighter is rejected.
        p.ranges[RejectionMap] = {0, 1};
    } catch (const InputError& e) {
        p.problem = e.what();
    }
    return p;
}

ImVec4 verdict_color(bool good) { return good ? ImVec4(0.35f, 0.85f, 0.45f, 1) : ImVec4(1.0f, 0.4f, 0.35f, 1); }

class CompareView final : public View {
public:
    explicit CompareView(Workbench& wb) : wb_(wb) {
        if (!wb.options.report.empty()) open_report_file(wb.options.report, wb.options.report_case);
        if (wb.options.images.size() == 2) load({wb.options.images[0], wb.options.images[1], std::nullopt});
        apply_mode_option();
    }
    const char* title() const override { return "Compare"; }
    const char* name() const override { return "compare"; }
    bool busy() const override { return job_.running() || pending_; }

    // Two files: A and B. One image: A, then B. A results JSON or a folder:
    // a regression report.
    void on_drop(const std::vector<std::string>& files) override {
        if (files.size() == 1 && (std::filesystem::is_directory(files[0]) ||
                                  std::filesystem::path(files[0]).extension() == ".json")) {
            open_report_file(files[0], "");
            return;
        }
        if (files.size() >= 2) {
            set_text(edit_a_, files[0]);
            set_text(edit_b_, files[1]);
        } else if (files.size() == 1) {
            const bool fill_b = edit_a_[0] != 0 && edit_b_[0] == 0;
            set_text(fill_b ? edit_b_ : edit_a_, files[0]);
            if (!fill_b) set_text(edit_b_, "");
        }
        if (edit_a_[0] && edit_b_[0]) load({edit_a_.data(), edit_b_.data(), std::nullopt});
    }

    void draw_sidebar() override {
        ImGui::TextDisabled("A is the reference, B the image under test.");
        ImGui::PushItemWidth(-70);
        ImGui::InputText("A (ref)", edit_a_.data(), edit_a_.size());
        ImGui::InputText("B (test)", edit_b_.data(), edit_b_.size());
        ImGui::PopItemWidth();
        if (ImGui::Button("compare")) load({edit_a_.data(), edit_b_.data(), std::nullopt});
        ImGui::SameLine();
        ImGui::TextDisabled("or drop files on the window");
        draw_report_picker();
        ImGui::Separator();
        int mode = static_cast<int>(mode_);
        ImGui::RadioButton("side by side", &mode, 0);
        ImGui::SameLine();
        ImGui::RadioButton("split", &mode, 1);
        ImGui::RadioButton("flicker", &mode, 2);
        ImGui::SameLine();
        ImGui::RadioButton("error map", &mode, 3);
        mode_ = static_cast<CompareMode>(mode);
        ImGui::PushItemWidth(-90);
        if (mode_ == CompareMode::Split) ImGui::SliderFloat("split", &split_, 0.0f, 1.0f);
        if (mode_ == CompareMode::Error) {
            if (ImGui::BeginCombo("map", map_label(metric_).c_str())) {
                for (int m = 0; m < MapCount; ++m)
                    if (ImGui::Selectable(map_label(m).c_str(), m == metric_)) metric_ = m;
                ImGui::EndCombo();
            }
            const char* maps[] = {"magma", "turbo"};
            if (!map_is_signed(metric_)) ImGui::Combo("false colour", &false_color_, maps, 2);
            ImGui::Checkbox("automatic range", &auto_range_);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("0 to the 99.5th percentile of |value| (as the report)");
            if (!auto_range_)
                ImGui::SliderFloat("range", &manual_range_, 1e-4f, 100.0f, "%.4g", ImGuiSliderFlags_Logarithmic);
        } else {
            if (ImGui::SliderFloat("exposure", &exposure_, -10.0f, 10.0f, "%+.1f stops")) auto_exposure_ = false;
            if (ImGui::Checkbox("auto exposure", &auto_exposure_) && auto_exposure_) apply_auto_exposure();
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("maps A's mean luminance to middle grey (0.18)");
            ImGui::SliderFloat("gamma", &gamma_, 1.0f, 3.0f, "%.2f");
        }
        ImGui::SliderFloat("zoom", &zoom_, 0.25f, 64.0f, "%.2f×", ImGuiSliderFlags_Logarithmic);
        ImGui::PopItemWidth();
        if (ImGui::Button("fit")) {
            zoom_ = 1;
            center_ = {0.5f, 0.5f};
        }
        ImGui::SameLine();
        ImGui::TextDisabled("wheel: zoom, drag: pan (both panels)");
        draw_metrics();
    }

    void update() override { collect(); }

    void draw_content(const ImVec2& size) override {
        if (job_.running()) ImGui::ProgressBar(static_cast<float>(job_.progress()), ImVec2(240, 0), "comparing…");
        if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", error_.c_str());
        if (!pair_) {
            ImGui::TextWrapped("Open two images (EXR or PNG) in the side panel, drop them on the window, or start with "
                               "--images A B (A is the reference). A regression report: --report-case RESULTS NAME, "
                               "or drop its results JSON.");
            return;
        }
        draw_verdict(size.x);
        if (!pair_->problem.empty()) ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "no metrics: %s", pair_->problem.c_str());
        const float inspector = 2 * ImGui::GetTextLineHeightWithSpacing() + 10;
        const ImVec2 area(size.x, ImGui::GetContentRegionAvail().y - inspector);
        hover_.reset();
        const bool error_mode = mode_ == CompareMode::Error && pair_->comparable();
        if (mode_ == CompareMode::SideBySide) {
            const ImVec2 half((area.x - 8) / 2, area.y);
            draw_panel(0, 0, half, "compare.a", "A (reference): " + pair_->request.reference);
            ImGui::SameLine(0, 8);
            draw_panel(1, 1, half, "compare.b", "B (test): " + pair_->request.test);
        } else {
            const int shader_mode = mode_ == CompareMode::Split     ? 2
                                    : mode_ == CompareMode::Flicker ? (std::fmod(ImGui::GetTime(), 1.0) < 0.5 ? 0 : 1)
                                    : error_mode                    ? 3
                                                                    : 0;
            const ImVec2 panel(error_mode ? area.x - 100 : area.x, area.y);
            draw_panel(0, shader_mode, panel, "compare.image", caption(shader_mode));
            if (error_mode) {
                ImGui::SameLine(0, 6);
                const compare::ValueRange r = range();
                ImGui::BeginGroup();
                ImGui::TextDisabled("%s", metric_ == RejectionMap ? "z-test" : compare::metric_name(compare::AllErrorMetrics[static_cast<std::size_t>(metric_)]).c_str());
                draw_color_bar(wb_.programs, bar_, static_cast<float>(r.low), static_cast<float>(r.high), colormap(),
                               panel.y - 2 * ImGui::GetTextLineHeightWithSpacing(), "%.3g");
                ImGui::EndGroup();
                Regions::instance().add("compare.colorbar", ImGui::GetItemRectMin().x, ImGui::GetItemRectMin().y,
                                        ImGui::GetItemRectSize().x, ImGui::GetItemRectSize().y);
            }
        }
        draw_inspector();
    }

    void load_settings(const nlohmann::json& j) override {
        mode_ = static_cast<CompareMode>(setting_or(j, "mode", 0));
        metric_ = std::clamp(setting_or(j, "metric", 1), 0, MapCount - 1);
        apply_mode_option();
        false_color_ = setting_or(j, "false_color", 0);
        exposure_ = setting_or(j, "exposure", 0.0f);
        auto_exposure_ = setting_or(j, "auto_exposure", true);
        gamma_ = setting_or(j, "gamma", 2.2f);
        if (wb_.options.report.empty()) set_text(report_path_, setting_or<std::string>(j, "report", ""));
        if (wb_.options.images.empty() && wb_.options.report.empty()) {
            set_text(edit_a_, setting_or<std::string>(j, "a", ""));
            set_text(edit_b_, setting_or<std::string>(j, "b", ""));
            if (edit_a_[0] && edit_b_[0] && !wb_.screenshot_mode()) load({edit_a_.data(), edit_b_.data(), std::nullopt});
        }
    }
    void save_settings(nlohmann::json& j) const override {
        j = {{"mode", static_cast<int>(mode_)}, {"metric", metric_},         {"false_color", false_color_},
             {"exposure", exposure_},          {"auto_exposure", auto_exposure_}, {"gamma", gamma_},           {"a", std::string(edit_a_.data())},
             {"b", std::string(edit_b_.data())}, {"report", std::string(report_path_.data())}};
    }

private:
    using TextBuffer = std::array<char, 1024>;
    static void set_text(TextBuffer& buffer, const std::string& text) {
        std::snprintf(buffer.data(), buffer.size(), "%s", text.c_str());
    }

    void apply_mode_option() {
        const std::string& m = wb_.options.compare_mode;
        if (m == "side") mode_ = CompareMode::SideBySide;
        if (m == "split") mode_ = CompareMode::Split;
        if (m == "flicker") mode_ = CompareMode::Flicker;
        if (m == "error") mode_ = CompareMode::Error;
    }

    void load(CompareRequest request) {
        error_.clear();
        if (!request.report_case) open_case_.clear();
        set_text(edit_a_, request.reference);
        set_text(edit_b_, request.test);
        job_.start([request](JobControl& c) { return load_pair(request, c); });
        pending_ = true;
    }

    // Reads the results file; opens case `name`, or with an empty name the
    // first case that did not pass (the interesting one), if any.
    void open_report_file(const std::string& path, const std::string& name) {
        set_text(report_path_, path);
        try {
            report_ = open_report(path);
            report_error_.clear();
            if (!name.empty()) open_report_case(find_case(*report_, name));
        } catch (const InputError& e) {
            report_.reset();
            report_error_ = e.what();
            if (!name.empty()) error_ = e.what();
        }
    }

    void open_report_case(const regress::CaseResult& c) {
        open_case_ = c.name;
        load({c.reference_image, c.test_image, c});
    }

    void draw_report_picker() {
        ImGui::Separator();
        ImGui::Text("Regression report");
        ImGui::PushItemWidth(-70);
        const bool entered = ImGui::InputText("results", report_path_.data(), report_path_.size(),
                                              ImGuiInputTextFlags_EnterReturnsTrue);
        ImGui::PopItemWidth();
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("`warpbench regress --json FILE` output, or a folder holding it");
        if (entered || ImGui::Button("open report")) open_report_file(report_path_.data(), "");
        if (!report_error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", report_error_.c_str());
        if (!report_) return;
        ImGui::TextDisabled("%zu cases — click one to compare it", report_->results.cases.size());
        ImGui::BeginChild("cases", ImVec2(0, std::min(160.0f, 22.0f * report_->results.cases.size() + 8)), true);
        for (const auto& c : report_->results.cases) {
            const bool pass = c.verdict == regress::Verdict::Pass;
            ImGui::TextColored(verdict_color(pass), "%-5s", regress::verdict_name(c.verdict).c_str());
            ImGui::SameLine(52);
            if (ImGui::Selectable(c.name.c_str(), c.name == open_case_)) open_report_case(c);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("%s, %u spp\nrelMSE %.3g, %.3f %% of pixel-channels pass%s%s", c.integrator.c_str(),
                                  c.spp, c.metrics.relmse, 100 * c.pass_fraction, c.reason.empty() ? "" : "\n",
                                  c.reason.c_str());
        }
        ImGui::EndChild();
    }

    void collect() {
        if (auto p = job_.take()) {
            pending_ = false;
            texture_a_.upload_float(p->a.width(), p->a.height(), 3, p->a.data());
            texture_b_.upload_float(p->b.width(), p->b.height(), 3, p->b.data());
            pair_ = std::move(*p);
            uploaded_map_ = -1;
            if (auto_exposure_) apply_auto_exposure();
            // A failing case opens on RAE, as in the report: the problem is what one sees.
            if (pair_->judged && pair_->judged->verdict != regress::Verdict::Pass && wb_.options.compare_mode.empty()) {
                mode_ = CompareMode::Error;
                metric_ = 3;
            }
        } else if (pending_ && !job_.running()) {
            pending_ = false;
            error_ = job_.last_error();
        }
    }

    // The reference's mean luminance (from the library's metrics) to middle
    // grey, 0.18 (Reinhard et al. 2002's key value).
    void apply_auto_exposure() {
        if (!pair_ || !pair_->comparable()) return;
        const double mean = pair_->comparison->metrics.mean_luminance_reference;
        if (mean > 0) exposure_ = static_cast<float>(std::clamp(std::log2(0.18 / mean), -10.0, 10.0));
    }

    int colormap() const { return map_is_signed(metric_) ? Diverging : false_color_ == 1 ? Turbo : Magma; }
    compare::ValueRange range() const {
        if (auto_range_ && pair_) return pair_->ranges[static_cast<std::size_t>(metric_)];
        return {map_is_signed(metric_) ? -manual_range_ : 0.0, manual_range_};
    }

    std::string caption(int shader_mode) const {
        if (shader_mode == 2) return "split: A (reference, left) | B (test, right) — drag the slider in the side panel";
        if (shader_mode == 3) {
            if (metric_ == RejectionMap) return "z-test per pixel: 1 = at the rejection level, brighter = rejected";
            return "error map " + map_label(metric_) + " (mean over R, G, B)";
        }
        return shader_mode == 0 ? "A (reference): " + pair_->request.reference : "B (test): " + pair_->request.test;
    }

    // The verdict of the z-test, or for a report case that of
    // regress::judge (the runner's own judgement) beside the recorded one.
    void draw_verdict(float width) {
        if (!pair_->comparable()) return;
        const compare::ZTestResult& z = pair_->comparison->z_test;
        const compare::ImageMetrics& m = pair_->comparison->metrics;
        BannerText text;
        bool good = z.passed;
        if (pair_->judged) {
            const regress::CaseResult& now = *pair_->judged;
            good = now.verdict == regress::Verdict::Pass;
            text.headline = fmt::format("{} — case {} of the regression report", good ? "PASS" : "FAIL", now.name);
            text.subject = fmt::format("{}, {} spp, against {}   (recorded in the report: {})", now.integrator, now.spp,
                                       now.reference_label, regress::verdict_name(pair_->request.report_case->verdict));
        } else {
            text.headline = good ? "CONSISTENT — B is A up to noise (per-pixel z-test)"
                                 : "DIFFERENT — B is not A up to noise (per-pixel z-test)";
            text.subject = fmt::format("B = {}   against   A = {}", pair_->request.test, pair_->request.reference);
        }
        text.detail = fmt::format("{} of {} pixel-channels rejected ({:.3f} % pass)    relMSE = {:.4g}    MAE = {:.4g}",
                                  z.rejected, z.pixel_channels, 100 * z.pass_fraction, m.relmse, m.mae);
        const std::string reason = pair_->judged ? pair_->judged->reason : z.reason;
        if (!reason.empty()) text.detail += "    " + reason;
        if (!pair_->has_variance) text.detail += "    (neither file has variance channels: only round-off is allowed)";
        draw_verdict_banner("compare.banner", width, good ? Verdict::Good : Verdict::Bad, text);
    }

    // Image rectangle shown: zoom 1 fits the image, centre_ in image uv.
    void view_transform(const ImVec2& panel, Eigen::Vector2f& offset, Eigen::Vector2f& scale) const {
        const float w = static_cast<float>(pair_->a.width()), h = static_cast<float>(pair_->a.height());
        const float pixels_per_texel = std::min(panel.x / w, panel.y / h) * zoom_;
        scale = Eigen::Vector2f(panel.x / pixels_per_texel / w, panel.y / pixels_per_texel / h);
        offset = center_ - scale / 2;
    }

    void bind_error_map() {
        if (uploaded_map_ == metric_) return;
        const Image& map = pair_->maps[static_cast<std::size_t>(metric_)];
        error_map_.upload_float(map.width(), map.height(), 1, map.data());
        uploaded_map_ = metric_;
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
        if (shader_mode == 3) {
            bind_error_map();
            error_map_.bind(2);
        }
        p.set("image_a", 0);
        p.set("image_b", 1);
        p.set("scalar_map", 2);
        p.set("mode", shader_mode);
        p.set("split_x", split_);
        p.set("exposure", exposure_);
        p.set("gamma", gamma_);
        p.set("false_color", shader_mode == 3 ? colormap() : -1);
        const compare::ValueRange r = range();
        p.set("value_range", Eigen::Vector2f(static_cast<float>(r.low), static_cast<float>(r.high)));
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
        const int x = static_cast<int>(std::floor(p.x() * pair_->a.width()));
        const int y = static_cast<int>(std::floor(p.y() * pair_->a.height()));
        if (x >= 0 && y >= 0 && x < pair_->a.width() && y < pair_->a.height()) hover_ = Eigen::Vector2i(x, y);
    }

    void draw_inspector() {
        ImGui::Separator();
        if (!hover_) {
            ImGui::TextDisabled("Pixel inspector: hover a pixel.");
            return;
        }
        const int x = hover_->x(), y = hover_->y();
        const Color3f a = pair_->a.color(x, y);
        ImGui::Text("pixel (%d, %d)   A = (%.5g, %.5g, %.5g)", x, y, a[0], a[1], a[2]);
        if (!pair_->comparable() || x >= pair_->b.width() || y >= pair_->b.height()) return;
        const Color3f b = pair_->b.color(x, y);
        ImGui::Text("B = (%.5g, %.5g, %.5g)", b[0], b[1], b[2]);
        ImGui::SameLine();
        if (metric_ == RejectionMap) {
            const Image& pv = pair_->comparison->z_test.p_values;
            ImGui::Text("   z-test p = (%.3g, %.3g, %.3g), rejected below %.3g", pv.at(x, y, 0), pv.at(x, y, 1),
                        pv.at(x, y, 2), pair_->comparison->z_test.significance);
            return;
        }
        const compare::ErrorMetric m = compare::AllErrorMetrics[static_cast<std::size_t>(metric_)];
        ImGui::Text("   %s = (%.4g, %.4g, %.4g)", compare::metric_name(m).c_str(), compare::pixel_error(m, b[0], a[0]),
                    compare::pixel_error(m, b[1], a[1]), compare::pixel_error(m, b[2], a[2]));
    }

    // The numbers `warpbench diff` prints, from the same library calls.
    void draw_metrics() {
        if (!pair_ || !pair_->comparable()) return;
        const compare::ImageMetrics& m = pair_->comparison->metrics;
        const compare::ZTestResult& z = pair_->comparison->z_test;
        ImGui::Separator();
        ImGui::Text("Metrics of B against A (validation/compare)");
        if (ImGui::BeginTable("metrics", 2, ImGuiTableFlags_SizingFixedFit)) {
            auto row = [](const char* name, const std::string& value) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(name);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(value.c_str());
            };
            row("relMSE", fmt::format("{:.4g}", m.relmse));
            row("MSE", fmt::format("{:.4g}", m.mse));
            row("MAE", fmt::format("{:.4g}", m.mae));
            row("max |B − A|", fmt::format("{:.4g} at ({}, {})", m.max_abs_error, m.max_error_x, m.max_error_y));
            row("mean luminance", fmt::format("A {:.4g}, B {:.4g}", m.mean_luminance_reference, m.mean_luminance_test));
            if (m.nonfinite > 0) row("NaN / Inf in B", fmt::format("{}", m.nonfinite));
            row("z-test rejects", fmt::format("{} / {}", z.rejected, z.pixel_channels));
            row("pass fraction", fmt::format("{:.3f} %", 100 * z.pass_fraction));
            row("level (Šidák)", fmt::format("{:.2g} per channel", z.significance));
            row("smallest p", fmt::format("{:.3g}", z.min_p_value));
            ImGui::EndTable();
        }
    }

    Workbench& wb_;
    TextBuffer edit_a_{}, edit_b_{}, report_path_{};
    BackgroundJob<LoadedPair> job_;
    bool pending_ = false;
    std::optional<LoadedPair> pair_;
    std::optional<OpenedReport> report_;
    std::string open_case_, error_, report_error_;
    Texture texture_a_, texture_b_, error_map_;
    int uploaded_map_ = -1;
    RenderTarget targets_[2], bar_;
    CompareMode mode_ = CompareMode::SideBySide;
    int metric_ = 1, false_color_ = 0;
    bool auto_range_ = true, auto_exposure_ = true;
    float manual_range_ = 0.1f, split_ = 0.5f, exposure_ = 0, gamma_ = 2.2f, zoom_ = 1;
    Eigen::Vector2f center_{0.5f, 0.5f};
    std::optional<Eigen::Vector2i> hover_;
};

}  // namespace

std::unique_ptr<View> make_compare_view(Workbench& wb) { return std::make_unique<CompareView>(wb); }

}  // namespace wb::gui
