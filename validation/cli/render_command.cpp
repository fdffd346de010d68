#include "validation/cli/render_command.h"

#include "renderer/core/log.h"
#include "renderer/image/exr.h"
#include "renderer/image/png.h"
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"
#include "validation/cli/progress_display.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace wb::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArguments {
    std::string scene;
    std::string output;
    std::optional<uint32_t> spp;
    std::string integrator;
    int threads = 0;
    std::optional<uint64_t> seed;
    std::vector<std::string> defines;
    bool variance = false;
};

// Set by SIGINT; the renderer polls it before each tile.
std::atomic<bool> interrupt_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only touch lock-free atomics");

extern "C" void request_interrupt(int) { interrupt_requested.store(true); }

// Routes the first Ctrl-C to a clean stop while alive; a second one (the
// handler resets itself) kills the process as usual.
class InterruptScope {
public:
    InterruptScope() {
        interrupt_requested = false;
        struct sigaction action {};
        action.sa_handler = request_interrupt;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESETHAND;
        sigaction(SIGINT, &action, &previous_);
    }
    ~InterruptScope() { sigaction(SIGINT, &previous_, nullptr); }
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

private:
    struct sigaction previous_ {};
};

SceneDefines parse_defines(const std::vector<std::string>& defines) {
    SceneDefines out;
    for (const std::string& d : defines) {
        const auto eq = d.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(fmt::format("-D expects name=value, got '{}'", d));
        out[d.substr(0, eq)] = d.substr(eq + 1);
    }
    return out;
}

// -o as given, or out/<scene stem>.exr; the directory is created.
fs::path output_path(const RenderArguments& args) {
    const fs::path path = args.output.empty() ? fs::path("out") / fs::path(args.scene).stem().concat(".exr")
                                              : fs::path(args.output);
    if (path.extension() != ".exr") throw InputError(fmt::format("output '{}' must end in .exr", path.string()));
    std::error_code error;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), error);
    if (error) throw InputError(path.string(), 0, fmt::format("cannot create its directory: {}", error.message()));
    return path;
}

RenderOptions render_options(const RenderArguments& args, const Scene& scene) {
    RenderOptions options;
    options.spp = args.spp.value_or(scene.settings().spp);
    options.seed = args.seed.value_or(scene.settings().seed);
    options.threads = args.threads;
    options.with_variance = args.variance;
    options.cancel = &interrupt_requested;
    return options;
}

RenderResult render_with_progress(const Scene& scene, RenderOptions options) {
    InterruptScope interrupt_scope;
    ProgressDisplay display("render");
    options.progress = [&](double fraction) { display.update(fraction); };
    return render(scene, options);
}

void write_outputs(const fs::path& exr, const RenderResult& result, const RenderOptions& options, const Scene& scene) {
    RenderAttributes attributes;
    attributes.spp = static_cast<int>(result.spp);
    attributes.seconds = static_cast<float>(result.seconds);
    attributes.seed = options.seed;
    attributes.integrator = scene.integrator().type();
    attributes.partial = result.partial;
    write_exr(exr.string(), result.image, attributes);
    write_png(fs::path(exr).replace_extension(".png").string(), result.image);
}

int run_render(const RenderArguments& args) {
    const fs::path output = output_path(args);
    std::unique_ptr<Scene> scene = load_scene(args.scene, parse_defines(args.defines));
    if (!args.integrator.empty()) scene->set_integrator(create_integrator(args.integrator));
    const RenderOptions options = render_options(args, *scene);
    const RenderResult result = render_with_progress(*scene, options);

    if (result.invalid_samples > 0)
        warn("{} samples were NaN or infinite and were left out of the image", result.invalid_samples);
    const Vector2i& size = scene->camera().resolution();
    if (result.spp == 0) {
        std::fprintf(stderr, "interrupted before the first pass completed; nothing written\n");
        return ExitInterrupted;
    }
    write_outputs(output, result, options, *scene);
    std::printf("%dx%d, %u spp%s, %.2f s, %.3g M samples/s -> %s\n", size.x(), size.y(), result.spp,
                result.partial ? fmt::format(" (interrupted, of {})", options.spp).c_str() : "", result.seconds,
                result.samples_per_second * 1e-6, output.string().c_str());
    return result.partial ? ExitInterrupted : ExitOk;
}

}  // namespace

Subcommand add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArguments>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene (Mitsuba 3 or Nori XML) to OpenEXR and a PNG preview");
    cmd->footer(
        "Writes OUT.exr (32-bit float RGB; header attributes spp, seconds, seed, integrator, partial) and\n"
        "OUT.png (sRGB preview, clamped) beside it. Ctrl-C stops after the tiles in flight and writes the\n"
        "complete passes done so far, marked partial; the exit code is then 130. Bad input exits with 2.");
    cmd->add_option("scene", args->scene, "Scene file; the dialect is detected from its root element")->required();
    cmd->add_option("-o,--output", args->output, "Output .exr path (default out/<scene-file-stem>.exr)");
    cmd->add_option("--spp", args->spp, "Samples per pixel (default: the scene's sampler sample_count)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--integrator", args->integrator,
                    fmt::format("Use this integrator instead of the scene's ({})", fmt::join(integrator_names(), ", ")));
    cmd->add_option("--threads", args->threads, "Worker threads; 0 uses all cores (the image does not depend on it)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", args->seed, "Seed of the sample streams (default: the scene's, else 0)");
    cmd->add_option("-D", args->defines, "Override a Mitsuba <default> value: -D name=value (repeatable)")
        ->allow_extra_args(false);
    cmd->add_flag("--variance", args->variance,
                  "Also write variance.R/G/B (variance of each pixel's mean estimate) and n_eff (effective "
                  "sample count) channels");
    return {cmd, [args] { return run_render(*args); }};
}

}  // namespace wb::cli
