#include "validation/cli/bench_render_command.h"

#include "renderer/core/log.h"
#include "renderer/image/exr.h"
#include "renderer/render/render.h"
#include "renderer/scene/scene.h"
#include "validation/cli/mitsuba_run.h"
#include "validation/cli/load_average.h"
#include "validation/cli/peak_rss.h"
#include "validation/cli/traversal_ceiling.h"
#include "validation/compare/metrics.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <thread>

namespace wb::cli {
namespace {

namespace fs = std::filesystem;

constexpr double MiB = 1024.0 * 1024.0;
// Issue #7: peak RSS stays within the image buffers plus this.
constexpr double MemoryAllowance = 64 * MiB;

// Issue #4's targets (on 2 cores).
constexpr double TargetRelMseRatio = 1.0;     // Mitsuba llvm_ad_rgb relMSE / ours, at equal time
constexpr double TargetScalarSpeedup = 3.0;   // our samples/s / Mitsuba scalar_rgb's
constexpr double TargetCeilingFraction = 0.7;  // our rays/s / Embree's on random rays

struct BenchRenderOptions {
    double seconds = 20;
    std::vector<std::string> scenes{"cbox", "veach"};
    bool no_mitsuba = false;
    int threads = 0;
    uint64_t seed = 0;
    std::string scenes_dir = "scenes";
    std::string mitsuba_script = "scripts/mitsuba-bench";
    std::string python = "python3";
};

struct BenchScene {
    std::string name, file, reference;
};

// The scene and reference files of `name` from scenes/scenes.json.
BenchScene find_scene(const fs::path& dir, const std::string& name) {
    const fs::path manifest = dir / "scenes.json";
    std::ifstream in(manifest);
    if (!in) throw InputError(manifest.string(), 0, "cannot open the scene manifest (see --scenes-dir)");
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.contains("scenes")) throw InputError(manifest.string(), 0, "expected {\"scenes\": [...]}");
    for (const auto& entry : j["scenes"])
        if (entry.value("name", "") == name)
            return {name, (dir / entry.at("file").get<std::string>()).string(),
                    (dir / entry.at("reference").get<std::string>()).string()};
    throw InputError(manifest.string(), 0, fmt::format("no scene named '{}'", name));
}

// One renderer's equal-time render of a scene.
struct Row {
    std::string renderer;
    double seconds = 0;
    uint64_t spp = 0;
    double samples_per_second = 0;
    std::optional<double> rays_per_second;
    compare::ImageMetrics error;
    std::optional<double> jit_seconds;
    // relMSE against the truth: the reference's own noise taken out when it
    // has variance channels (ours do), else pbrt's relMSE as it is.
    double relmse() const { return error.relmse_without_reference_noise.value_or(error.relmse); }
};

compare::ImageMetrics error_of(const Image& image, const Image& reference, const std::string& name) {
    return compare::compute_metrics(compare::ImagePair(image, reference, name, "reference"));
}

int resolved_threads(int threads) {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

struct OurRender {
    Row row;
    uint64_t buffer_bytes = 0;
};

OurRender render_ours(Scene& scene, const Image& reference, const BenchRenderOptions& o) {
    RenderOptions options;
    options.spp = std::numeric_limits<uint32_t>::max();
    options.time_budget = o.seconds;
    options.threads = o.threads;
    options.seed = o.seed;
    options.with_variance = false;
    scene.reset_ray_count();
    const RenderResult result = render(scene, options);
    Row row{fmt::format("warpbench {}", scene.integrator().type()), result.seconds, result.spp,
            result.samples_per_second, static_cast<double>(scene.rays_traced()) / result.seconds,
            error_of(result.image, reference, "warpbench"), std::nullopt};
    return {row, result.buffer_bytes};
}

std::optional<Row> render_mitsuba(const BenchScene& scene, const std::string& variant, const Image& reference,
                                  const BenchRenderOptions& o, uint64_t& buffer_bytes) {
    const MitsubaRun run = run_mitsuba({o.python, o.mitsuba_script, scene.file, variant, o.seconds, resolved_threads(o.threads)});
    if (!run.skipped.empty()) {
        fmt::print("{:<7}mitsuba {:<19} skipped: {}\n", scene.name, variant, run.skipped);
        return std::nullopt;
    }
    buffer_bytes += run.image.buffer_bytes();
    return Row{fmt::format("mitsuba {} {}", run.version, variant), run.render_seconds, run.spp,
               run.samples_per_second, std::nullopt, error_of(run.image, reference, variant), run.jit_seconds};
}

void print_header() {
    fmt::print("{:<7}{:<27}{:>8}{:>8}{:>13}{:>10}{:>12}{:>12}{:>8}\n", "scene", "renderer", "seconds", "spp", "Msamples/s",
               "Mrays/s", "relMSE", "own relMSE", "JIT s");
}

void print_row(const std::string& scene, const Row& r) {
    const auto& own = r.error.relmse_without_reference_noise;
    fmt::print("{:<7}{:<27}{:>8.2f}{:>8}{:>13.3f}{:>10}{:>12.4g}{:>12}{:>8}\n", scene, r.renderer, r.seconds, r.spp,
               r.samples_per_second * 1e-6, r.rays_per_second ? fmt::format("{:.3f}", *r.rays_per_second * 1e-6) : "-",
               r.error.relmse, own ? fmt::format("{:.4g}", *own) : "-",
               r.jit_seconds ? fmt::format("{:.2f}", *r.jit_seconds) : "-");
}

std::string verdict(double value, double target) { return value >= target ? "met" : "MISSED"; }

// Which relMSE a ratio compares, and the plain one beside it.
std::string noise_note(const Row& ours, const Row& theirs) {
    if (!ours.error.relmse_without_reference_noise || !theirs.error.relmse_without_reference_noise) return "";
    return fmt::format(" (own relMSE, the reference's noise taken out; plain relMSE: {:.2f})",
                       theirs.error.relmse / ours.error.relmse);
}

void print_ratios(const Row& ours, const std::optional<Row>& llvm, const std::optional<Row>& scalar) {
    if (llvm) {
        const double ratio = llvm->relmse() / ours.relmse();
        fmt::print("       relMSE llvm_ad_rgb / ours at equal time: {:.2f}{} (target >= {:.0f}: {})\n", ratio,
                   noise_note(ours, *llvm), TargetRelMseRatio, verdict(ratio, TargetRelMseRatio));
        fmt::print("       samples/s ours / llvm_ad_rgb: {:.2f}\n", ours.samples_per_second / llvm->samples_per_second);
    }
    if (scalar) {
        const double ratio = ours.samples_per_second / scalar->samples_per_second;
        fmt::print("       relMSE scalar_rgb / ours at equal time: {:.2f}{}\n", scalar->relmse() / ours.relmse(),
                   noise_note(ours, *scalar));
        fmt::print("       samples/s ours / scalar_rgb: {:.2f} (target >= {:.0f}: {})\n", ratio, TargetScalarSpeedup,
                   verdict(ratio, TargetScalarSpeedup));
    }
}

void print_ceiling(const Scene& scene, const Row& ours, const BenchRenderOptions& o) {
    const double seconds = std::clamp(o.seconds / 5, 0.1, 2.0);
    const TraversalCeiling ceiling = measure_traversal_ceiling(scene, seconds, o.threads);
    const double fraction = *ours.rays_per_second / ceiling.rays_per_second;
    fmt::print("       ceiling: Embree rtcIntersect1 alone on random rays in the bounding box ({:.0f}% hit): {:.3f} "
               "Mrays/s\n",
               100 * ceiling.hit_fraction, ceiling.rays_per_second * 1e-6);
    fmt::print("       ours reaches {:.0f}% of it (target >= {:.0f}%: {})\n", 100 * fraction,
               100 * TargetCeilingFraction, verdict(fraction, TargetCeilingFraction));
}

// What our render would reach if everything but traversal were free: the
// bound on any renderer that traces the same rays one at a time.
void print_traversal_share(Scene& scene, const Row& ours, const std::optional<Row>& scalar,
                           const BenchRenderOptions& o) {
    const OwnRayTraversal own = measure_own_ray_traversal(scene, std::clamp(o.seconds / 10, 0.1, 2.0), o.seed);
    const double share = own.share();
    fmt::print("       our own rays ({} from 1-thread renders, {:.0f}% hit or blocked) traced alone: {:.3f} Mrays/s on 1 "
               "thread; traversal is {:.0f}% of our render time\n",
               own.rays, 100.0 * static_cast<double>(own.hits) / static_cast<double>(std::max<uint64_t>(own.rays, 1)),
               own.rays_per_second() * 1e-6, 100 * share);
    if (!(share > 0)) return;
    const double bound = ours.samples_per_second / share;
    fmt::print("       with shading free: at most {:.3f} Msamples/s, {:.3f} Mrays/s\n", bound * 1e-6,
               *ours.rays_per_second / share * 1e-6);
    if (!scalar) return;
    // Seconds per sample: the target's budget, of which traversal takes
    // share / ours; the rest is what shading may keep of its (1 - share) / ours.
    const double needed = TargetScalarSpeedup * scalar->samples_per_second;
    const double shading_left = (1 / needed - share / ours.samples_per_second) /
                                ((1 - share) / ours.samples_per_second);
    fmt::print("       {:.0f}x scalar_rgb = {:.3f} Msamples/s: {}\n", TargetScalarSpeedup, needed * 1e-6,
               shading_left <= 0 ? std::string("beyond the bound, even with free shading")
                                 : fmt::format("needs all but traversal to take {:.0f}% of its time now", 100 * shading_left));
}

// Renders one scene with every renderer; returns the image bytes it held.
uint64_t bench_scene(const std::string& name, const BenchRenderOptions& o) {
    const BenchScene files = find_scene(o.scenes_dir, name);
    std::unique_ptr<Scene> scene = load_scene(files.file);
    const Image reference = read_exr(files.reference).image;
    OurRender ours = render_ours(*scene, reference, o);
    print_row(name, ours.row);
    uint64_t bytes = ours.buffer_bytes + reference.buffer_bytes();
    std::optional<Row> llvm, scalar;
    if (!o.no_mitsuba) {
        if ((llvm = render_mitsuba(files, "llvm_ad_rgb", reference, o, bytes))) print_row(name, *llvm);
        if ((scalar = render_mitsuba(files, "scalar_rgb", reference, o, bytes))) print_row(name, *scalar);
    }
    print_ratios(ours.row, llvm, scalar);
    print_ceiling(*scene, ours.row, o);
    print_traversal_share(*scene, ours.row, scalar, o);
    return bytes;
}

void print_memory(uint64_t image_bytes, bool ran_mitsuba) {
    const double budget = static_cast<double>(image_bytes) + MemoryAllowance;
    const bool within = static_cast<double>(peak_rss_bytes()) <= budget;
    fmt::print("{}: {} image buffers + 64 MiB ({:.1f} MiB)\n", peak_rss_line(image_bytes),
               within ? "within" : "EXCEEDS", budget / MiB);
    rusage children{};
    if (ran_mitsuba && getrusage(RUSAGE_CHILDREN, &children) == 0 && children.ru_maxrss > 0)
        fmt::print("Mitsuba's processes (not included above): peak RSS {:.1f} MiB\n", children.ru_maxrss * 1024 / MiB);
}

int run_bench_render(const BenchRenderOptions& o) {
    fmt::print("warpbench bench render: equal-time renders ({} s each) of {} on {} threads, seed {}\n", o.seconds,
               fmt::join(o.scenes, ", "), resolved_threads(o.threads), o.seed);
    fmt::print("machine: {} hardware threads; load average {} at start\n", std::thread::hardware_concurrency(),
               load_average());
    fmt::print("relMSE: mean over pixels and channels of (x - ref)^2 / (ref + 0.01)^2 (pbrt) against the scene's "
               "committed reference;\n"
               "own relMSE: the same with each term's reference variance subtracted (the error against the truth; the "
               "reference's own noise would otherwise dominate long renders);\n"
               "Mrays/s counts nearest-hit and shadow rays; Mitsuba's seconds exclude its JIT compilation "
               "(JIT s) and scene loading.\n");
    if (o.no_mitsuba) fmt::print("Mitsuba rows skipped: --no-mitsuba\n");
    print_header();
    uint64_t image_bytes = 0;
    for (const std::string& name : o.scenes) image_bytes = std::max(image_bytes, bench_scene(name, o));
    print_memory(image_bytes, !o.no_mitsuba);
    fmt::print("load average {} at the end\n", load_average());
    return ExitOk;
}

}  // namespace

Subcommand add_bench_render_command(CLI::App& bench) {
    auto o = std::make_shared<BenchRenderOptions>();
    CLI::App* cmd = bench.add_subcommand("render", "equal-time path tracing against Mitsuba 3 and the Embree ceiling");
    cmd->footer("Targets (issue #4, 2 cores): relMSE no worse than Mitsuba 3 llvm_ad_rgb at equal time, samples/s\n"
                ">= 3x Mitsuba scalar_rgb, >= 70% of the traversal ceiling; peak RSS within image buffers + 64 MiB.\n"
                "Mitsuba rows need `python3 -c 'import mitsuba'` to work; llvm_ad_rgb also needs libLLVM\n"
                "(DRJIT_LIBLLVM_PATH, or Debian's libllvm19). Always exits 0 unless the input is bad.");
    cmd->add_option("--seconds", o->seconds, "render time per renderer and scene")
        ->capture_default_str()->check(CLI::PositiveNumber);
    cmd->add_option("--scenes", o->scenes, "scene names from <scenes-dir>/scenes.json")
        ->capture_default_str()->delimiter(',');
    cmd->add_flag("--no-mitsuba", o->no_mitsuba, "skip the Mitsuba 3 rows");
    cmd->add_option("--threads", o->threads, "worker threads, for us and Mitsuba; 0 uses all cores")
        ->check(CLI::Range(0, 4096));
    cmd->add_option("--seed", o->seed, "seed of our sample streams")
        ->capture_default_str();
    cmd->add_option("--scenes-dir", o->scenes_dir, "directory holding scenes.json")
        ->capture_default_str();
    cmd->add_option("--mitsuba-script", o->mitsuba_script, "the Mitsuba helper (scripts/mitsuba-bench)")
        ->capture_default_str();
    cmd->add_option("--python", o->python, "Python interpreter for the helper")
        ->capture_default_str();
    return {cmd, [o] { return run_bench_render(*o); }};
}

}  // namespace wb::cli
