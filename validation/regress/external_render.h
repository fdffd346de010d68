// Rendering one case K times with an external renderer: for each render a
// folder of its own with the scene copy (scene_copy.h), the command run with
// a time limit (validation/process/child_process.h), and its EXR checked:
// exists, readable, the expected size, no NaN or infinite pixel.
#pragma once

#include "renderer/image/image.h"
#include "validation/regress/external_renderer.h"
#include "validation/regress/suite.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace wb::regress {

struct ExternalRenderOptions {
    int renders = 8;
    double timeout = 600;  // seconds per render
    int threads = 0;       // {threads}; 0: the machine's hardware threads
    std::string work_directory;  // the renders' folders go here
    const std::atomic<bool>* cancel = nullptr;
    std::function<void(const std::string&)> log;
};

struct ExternalRenders {
    std::vector<Image> images;       // R, G, B of each render
    std::vector<std::string> files;  // the EXRs they wrote
    std::vector<double> seconds;     // wall time of each
    std::string command_line;        // of the first render
};

// A render that failed: the case is an error naming the command and showing
// the end of the renderer's standard error.
class RendererFailure : public InputError {
public:
    RendererFailure(const std::string& what, std::string command_line, std::string stderr_tail)
        : InputError(what), command_line(std::move(command_line)), stderr_tail(std::move(stderr_tail)) {}
    std::string command_line, stderr_tail;
};

// Seed of render k of a case: independent streams for any renderer that
// hashes its seed; small enough for a 32-bit seed.
uint64_t render_seed(uint64_t case_seed, int k);

// Renders `spec` (an spp budget) K times at width x height. Throws
// RendererFailure for the first render that fails; Interrupted when cancelled.
ExternalRenders run_external_renders(const ExternalRenderer& renderer, const SuiteCase& c, const RenderSpec& spec,
                                     int width, int height, const ExternalRenderOptions& options);

}  // namespace wb::regress
