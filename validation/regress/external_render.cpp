#include "validation/regress/external_render.h"

#include "renderer/image/exr.h"
#include "validation/process/child_process.h"
#include "validation/regress/runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

namespace wb::regress {

namespace fs = std::filesystem;

uint64_t render_seed(uint64_t case_seed, int k) { return (case_seed * 64 + uint64_t(k)) % 2147483647u; }

namespace {

// The last few lines of a renderer's standard error.
std::string last_lines(const std::string& text, size_t lines) {
    size_t end = text.size();
    while (end > 0 && (text[end - 1] == '\n' || text[end - 1] == '\r')) --end;
    size_t start = end;
    for (size_t n = 0; start > 0 && n < lines; --start)
        if (text[start - 1] == '\n' && ++n == lines) break;
    return text.substr(start, end - start);
}

size_t nonfinite_values(const Image& rgb) {
    size_t count = 0;
    const size_t n = size_t(rgb.width()) * size_t(rgb.height()) * 3;
    for (size_t i = 0; i < n; ++i) count += std::isfinite(rgb.data()[i]) ? 0 : 1;
    return count;
}

class RenderRun {
public:
    RenderRun(const ExternalRenderer& renderer, const SuiteCase& c, const RenderSpec& spec, int width, int height,
              const ExternalRenderOptions& options)
        : renderer_(renderer), case_(c), spec_(spec), width_(width), height_(height), options_(options) {}

    void render(int k, ExternalRenders& out) const {
        const fs::path dir = fs::path(options_.work_directory) / fmt::format("{}.render-{}", case_.name, k);
        fs::remove_all(dir);
        fs::create_directories(dir);
        const fs::path scene = dir / fs::path(case_.scene).filename();
        SceneSettings settings{spec_.budget.spp, render_seed(spec_.seed, k), width_, height_, case_.defines,
                               spec_.integrator, renderer_.float32_film};
        write_scene_copy(case_.scene, scene.string(), settings);
        const fs::path image = renderer_.writes_beside_scene ? fs::path(scene).replace_extension(".exr") : dir / "out.exr";
        const TemplateValues values{scene.string(), image.string(), spec_.budget.spp, settings.seed, threads(), width_, height_};
        process::ChildCommand command;
        command.argv = renderer_.command.expand(values);
        command.working_directory = dir.string();
        command.total_timeout = options_.timeout;
        command.echo_stderr = false;
        const std::string line = shell_line(command.argv);
        if (k == 0) out.command_line = line;
        if (options_.log) options_.log(fmt::format("{}: render {} of {}: {}", case_.name, k + 1, options_.renders, line));

        const auto start = std::chrono::steady_clock::now();
        process::ChildOutcome outcome;
        try {
            outcome = process::run_child(command, {}, options_.cancel);
        } catch (const std::runtime_error& e) {
            throw RendererFailure(fmt::format("render {}: {}", k + 1, e.what()), line, "");
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (outcome.cancelled) throw Interrupted();
        const std::string tail = last_lines(outcome.stderr_tail, 12);
        const auto fail = [&](const std::string& what) {
            throw RendererFailure(fmt::format("render {} of {}: {}", k + 1, options_.renders, what), line, tail);
        };
        if (!outcome.clean()) fail(fmt::format("the renderer {}", outcome.describe_total(options_.timeout)));
        if (!fs::exists(image)) fail(fmt::format("the renderer exited cleanly but wrote no {}", image.string()));
        ExrFile file;
        try {
            file = read_exr(image.string());
        } catch (const InputError& e) {
            fail(fmt::format("the renderer wrote an unreadable EXR: {}", e.what()));
        }
        if (!file.image.has_channels(RgbChannels)) fail("the renderer's EXR has no R, G, B channels");
        if (file.image.width() != width_ || file.image.height() != height_)
            fail(fmt::format("the renderer wrote a {}x{} image, the reference is {}x{}", file.image.width(),
                             file.image.height(), width_, height_));
        Image rgb = file.image.select(RgbChannels);
        if (const size_t bad = nonfinite_values(rgb)) fail(fmt::format("{} pixel-channels of the image are NaN or infinite", bad));
        out.images.push_back(std::move(rgb));
        out.files.push_back(image.string());
        out.seconds.push_back(seconds);
    }

private:
    int threads() const {
        return options_.threads > 0 ? options_.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    }

    const ExternalRenderer& renderer_;
    const SuiteCase& case_;
    const RenderSpec& spec_;
    int width_, height_;
    const ExternalRenderOptions& options_;
};

}  // namespace

ExternalRenders run_external_renders(const ExternalRenderer& renderer, const SuiteCase& c, const RenderSpec& spec,
                                     int width, int height, const ExternalRenderOptions& options) {
    const RenderRun run(renderer, c, spec, width, height, options);
    ExternalRenders out;
    for (int k = 0; k < options.renders; ++k) run.render(k, out);
    return out;
}

}  // namespace wb::regress
