// Render: open a scene, render it progressively (the renderer's passes, each
// a complete unbiased image shown as soon as it is done), switch
// integrators, stop, save the EXR.
#include "app/core/background_job.h"
#include "app/core/screenshot.h"
#include "app/core/settings.h"
#include "app/gl/render_target.h"
#include "app/gl/texture.h"
#include "app/views/views.h"

#include "renderer/image/exr.h"
#include "renderer/integrators/integrator.h"
#include "renderer/render/film.h"
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"

#include <fmt/format.h>

#include <array>
#include <mutex>

namespace wb::gui {

namespace {

// The film after the latest complete pass, handed from the render thread
// to the UI.
struct Progressive {
    std::mutex mutex;
    Image image;
    uint32_t spp = 0;
    uint64_t version = 0;
    void publish(Image developed, uint32_t samples) {
        std::lock_guard lock(mutex);
        image = std::move(developed);
        spp = samples;
        ++version;
    }
};

struct RenderRequest {
    std::string scene, integrator;  // empty integrator: the file's
    uint32_t spp = 16;
    uint64_t seed = 0;
};

struct RenderSummary {
    uint32_t spp = 0;
    double seconds = 0;
    bool stopped = false;
    std::string integrator;
};

// One render of the requested samples; the renderer calls on_pass after
// each pass (1, 2, 4, ... spp per pass), each film a complete unbiased image
// that the next pass refines. The final image carries the variance channels
// (for the compare view's z-test); stopping keeps the complete passes.
RenderSummary render_progressively(const RenderRequest& request, Progressive& out, JobControl& control) {
    const auto scene = load_scene(request.scene, {}, request.integrator);
    RenderOptions options;
    options.spp = request.spp;
    options.seed = request.seed;
    options.cancel = control.cancel_flag();
    options.progress = [&](double f) { control.set_progress(f); };
    options.on_pass = [&](const PassReport& pass) { out.publish(pass.film.develop(false), pass.spp); };
    RenderResult r = render(*scene, options);
    if (r.spp > 0) out.publish(std::move(r.image), r.spp);
    return {r.spp, r.seconds, r.partial || control.cancelled(), scene->integrator().to_string()};
}

class RenderView final : public View {
public:
    explicit RenderView(Workbench& wb) : wb_(wb) {
        set_path(scene_path_, wb.options.scene);
        set_path(save_path_, "render.exr");
        if (!wb.options.scene.empty()) start();
    }
    const char* title() const override { return "Render"; }
    const char* name() const override { return "render"; }
    bool busy() const override { return job_.running(); }

    void on_drop(const std::vector<std::string>& files) override {
        if (files.empty()) return;
        set_path(scene_path_, files[0]);
        start();
    }

    void update() override {
        {
            std::lock_guard lock(progressive_->mutex);
            if (progressive_->version != shown_version_) {
                shown_version_ = progressive_->version;
                image_ = progressive_->image;
                shown_spp_ = progressive_->spp;
                const Image rgb = image_.select(RgbChannels);
                texture_.upload_float(rgb.width(), rgb.height(), 3, rgb.data());
            }
        }
        if (auto s = job_.take()) summary_ = *s;
        else if (!job_.running() && !job_.last_error().empty()) error_ = job_.last_error();
    }

    void draw_sidebar() override {
        ImGui::PushItemWidth(-80);
        ImGui::InputText("scene", scene_path_.data(), scene_path_.size());
        const auto names = integrator_names();
        if (ImGui::BeginCombo("integrator", integrator_.empty() ? "(from the file)" : integrator_.c_str())) {
            if (ImGui::Selectable("(from the file)", integrator_.empty())) integrator_.clear();
            for (const auto& n : names)
                if (ImGui::Selectable(n.c_str(), n == integrator_)) integrator_ = n;
            ImGui::EndCombo();
        }
        ImGui::SliderInt("spp", &spp_, 1, 4096, "%d", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderFloat("exposure", &exposure_, -8.0f, 8.0f, "%+.1f stops");
        ImGui::PopItemWidth();
        if (ImGui::Button(job_.running() ? "restart" : "render")) start();
        ImGui::SameLine();
        ImGui::BeginDisabled(!job_.running());
        if (ImGui::Button("stop")) job_.cancel();
        ImGui::EndDisabled();
        ImGui::Separator();
        ImGui::PushItemWidth(-80);
        ImGui::InputText("save as", save_path_.data(), save_path_.size());
        ImGui::PopItemWidth();
        ImGui::BeginDisabled(image_.width() == 0);
        if (ImGui::Button("save EXR")) save();
        ImGui::EndDisabled();
        if (!save_message_.empty()) ImGui::TextWrapped("%s", save_message_.c_str());
    }

    void draw_content(const ImVec2& size) override {
        if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", error_.c_str());
        if (job_.running())
            ImGui::ProgressBar(static_cast<float>(job_.progress()), ImVec2(320, 0),
                               fmt::format("rendering… showing {} spp", shown_spp_).c_str());
        else if (summary_)
            ImGui::Text("%s: %u spp in %.2f s%s", summary_->integrator.c_str(), summary_->spp, summary_->seconds,
                        summary_->stopped ? " (stopped)" : "");
        if (image_.width() == 0) {
            if (error_.empty() && !job_.running())
                ImGui::TextWrapped("Open a scene (Mitsuba 3 or Nori XML) in the side panel, drop it on the window, "
                                   "or start with --scene FILE.");
            return;
        }
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        const float scale = std::min(avail.x / image_.width(), avail.y / image_.height());
        const ImVec2 panel(image_.width() * scale, image_.height() * scale);
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const float clear[4] = {0, 0, 0, 1};
        target_.begin(static_cast<int>(panel.x), static_cast<int>(panel.y), clear);
        const ShaderProgram& p = *wb_.programs.image;
        p.use();
        texture_.bind(0);
        texture_.bind(1);
        p.set("image_a", 0);
        p.set("image_b", 1);
        p.set("mode", 0);
        p.set("exposure", exposure_);
        p.set("gamma", 2.2f);
        p.set("false_color", -1);
        p.set("view_offset", Eigen::Vector2f(0, 0));
        p.set("view_scale", Eigen::Vector2f(1, 1));
        glDisable(GL_DEPTH_TEST);
        wb_.programs.draw_quad();
        target_.end();
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(target_.texture())), panel, ImVec2(0, 1),
                     ImVec2(1, 0));
        Regions::instance().add("render.image", at.x, at.y, panel.x, panel.y);
        (void)size;
    }

    void load_settings(const nlohmann::json& j) override {
        if (wb_.options.scene.empty()) set_path(scene_path_, setting_or<std::string>(j, "scene", ""));
        integrator_ = setting_or<std::string>(j, "integrator", "");
        spp_ = setting_or(j, "spp", 16);
        exposure_ = setting_or(j, "exposure", 0.0f);
    }
    void save_settings(nlohmann::json& j) const override {
        j = {{"scene", std::string(scene_path_.data())}, {"integrator", integrator_}, {"spp", spp_},
             {"exposure", exposure_}};
    }

private:
    static void set_path(std::array<char, 1024>& buffer, const std::string& path) {
        std::snprintf(buffer.data(), buffer.size(), "%s", path.c_str());
    }

    void start() {
        error_.clear();
        summary_.reset();
        // A fresh hand-over slot, so a previous render still finishing its
        // level cannot overwrite the new one.
        progressive_ = std::make_shared<Progressive>();
        shown_version_ = 0;
        const RenderRequest request{scene_path_.data(), integrator_, static_cast<uint32_t>(spp_), 0};
        auto slot = progressive_;
        job_.start([request, slot](JobControl& c) { return render_progressively(request, *slot, c); });
    }

    void save() {
        try {
            RenderAttributes attributes;
            attributes.spp = static_cast<int>(shown_spp_);
            if (summary_) attributes.integrator = summary_->integrator;
            attributes.partial = job_.running() || (summary_ && summary_->stopped);
            write_exr(save_path_.data(), image_, attributes);
            save_message_ = fmt::format("saved {} ({} spp)", save_path_.data(), shown_spp_);
        } catch (const std::exception& e) {
            save_message_ = e.what();
        }
    }

    Workbench& wb_;
    std::array<char, 1024> scene_path_{}, save_path_{};
    std::string integrator_;
    int spp_ = 16;
    float exposure_ = 0;
    BackgroundJob<RenderSummary> job_;
    std::shared_ptr<Progressive> progressive_ = std::make_shared<Progressive>();
    uint64_t shown_version_ = 0;
    uint32_t shown_spp_ = 0;
    Image image_;
    Texture texture_;
    RenderTarget target_;
    std::optional<RenderSummary> summary_;
    std::string error_, save_message_;
};

}  // namespace

std::unique_ptr<View> make_render_view(Workbench& wb) { return std::make_unique<RenderView>(wb); }

}  // namespace wb::gui
