// Tiled, progressive, parallel rendering.
//
// The image is cut into 16x16 tiles and rendered in passes of a few samples
// per pixel each. In a pass every tile renders into its own ImageBlock (in
// parallel, oneTBB); then the blocks are merged into the Film in tile-index
// order. Sample j of pixel p is drawn from the sampler stream selected by
// (p, j, seed) whatever the pass, tile or thread, so the image is
// bit-identical for any thread count. The film is a valid, unbiased image
// after every complete pass; cancelling keeps only the complete passes.
#pragma once

#include "renderer/core/sampler.h"
#include "renderer/image/image.h"
#include "renderer/render/filter.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

namespace wb {

class Scene;

class Film;

// What a render has after one of its passes.
struct PassReport {
    uint32_t spp = 0;  // samples per pixel in the film
    double seconds = 0;
    const Film& film;
};

struct RenderOptions {
    uint32_t spp = 16;
    uint64_t seed = 0;
    int threads = 0;            // 0: all hardware threads
    uint32_t spp_per_pass = 0;  // 0: automatic (1, 2, 4, ... up to spp / 16)
    // Pixels per side (at least 1). 16: small scenes still have enough tiles
    // per pass to keep every thread busy until the pass ends.
    int tile_size = 16;
    bool with_variance = true;  // add variance.R/G/B and n_eff channels
    // Checked for each tile row; once set, the pass in flight is dropped.
    const std::atomic<bool>* cancel = nullptr;
    // Fraction of all samples done, called (serialised) after each tile.
    std::function<void(double)> progress;
    // Seconds; when > 0, passes continue until this much time is spent (or
    // spp is reached), each sized from the throughput measured so far. The
    // image is valid after every pass.
    double time_budget = 0;
    // Called after each complete pass with the film so far.
    std::function<void(const PassReport&)> on_pass;
};

struct RenderResult {
    Image image;  // R, G, B [, variance.R, variance.G, variance.B, n_eff]
    uint32_t spp = 0;  // samples per pixel actually in `image` (complete passes)
    double seconds = 0;
    double samples_per_second = 0;
    bool partial = false;  // cancelled before all requested samples were taken
    uint64_t invalid_samples = 0;  // NaN or infinite radiance, left out of the image
    // Bytes of the image buffers the render held: film, tile blocks, `image`.
    uint64_t buffer_bytes = 0;
};

// What is rendered: the film size, the reconstruction filter, and an
// estimate of the radiance through film position `film` (in pixels, (0, 0)
// top-left) using `sampler`, already positioned at the pixel sample.
struct RenderTask {
    Vector2i resolution;
    const ReconstructionFilter* filter = nullptr;
    std::function<Color3f(const Point2f& film, Sampler& sampler)> radiance;
};

RenderResult render(const RenderTask& task, const RenderOptions& options);

// The scene's camera, filter and integrator.
RenderResult render(const Scene& scene, const RenderOptions& options);

}  // namespace wb
