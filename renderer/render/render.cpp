#include "renderer/render/render.h"

#include "renderer/render/film.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <mutex>

namespace wb {
namespace {

struct Tile {
    Point2i offset;
    Vector2i size;
};

// Row-major tiles; their index is the merge order.
std::vector<Tile> make_tiles(const Vector2i& resolution, int tile_size) {
    std::vector<Tile> tiles;
    for (int y = 0; y < resolution.y(); y += tile_size)
        for (int x = 0; x < resolution.x(); x += tile_size)
            tiles.push_back({{x, y}, {std::min(tile_size, resolution.x() - x), std::min(tile_size, resolution.y() - y)}});
    return tiles;
}

// About 16 passes: fine enough that cancelling loses little, coarse enough
// that merging blocks costs little next to rendering them.
uint32_t samples_per_pass(const RenderOptions& options) {
    if (options.spp_per_pass > 0) return std::min(options.spp_per_pass, options.spp);
    return std::max(1u, (options.spp + 15) / 16);
}

// Serialises progress callbacks from worker threads.
class ProgressCounter {
public:
    ProgressCounter(const RenderOptions& options, double total) : callback_(options.progress), total_(total) {}
    void add(double samples) {
        if (!callback_) return;
        std::lock_guard lock(mutex_);
        done_ += samples;
        callback_(std::min(1.0, done_ / total_));
    }

private:
    const std::function<void(double)>& callback_;
    double total_, done_ = 0;
    std::mutex mutex_;
};

// Samples [first, first + count) of every pixel of the tile, in pixel order.
// Returns how many were not finite (and so left out).
uint64_t render_tile(const RenderTask& task, const Tile& tile, uint32_t first, uint32_t count, uint64_t seed,
                     ImageBlock& block) {
    Sampler sampler(1, seed);
    uint64_t invalid = 0;
    for (int y = tile.offset.y(); y < tile.offset.y() + tile.size.y(); ++y)
        for (int x = tile.offset.x(); x < tile.offset.x() + tile.size.x(); ++x)
            for (uint32_t j = first; j < first + count; ++j) {
                sampler.start_pixel_sample({x, y}, j);
                const Point2f film = Point2f(static_cast<float>(x), static_cast<float>(y)) + sampler.next_2d();
                const Color3f value = task.radiance(film, sampler);
                if (!value.allFinite()) {
                    ++invalid;
                    continue;
                }
                block.put(film, value);
            }
    return invalid;
}

bool cancelled(const RenderOptions& options) { return options.cancel && options.cancel->load(std::memory_order_relaxed); }

}  // namespace

RenderResult render(const RenderTask& task, const RenderOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Tile> tiles = make_tiles(task.resolution, options.tile_size);
    std::vector<ImageBlock> blocks;
    std::vector<const ImageBlock*> merge_order;
    blocks.reserve(tiles.size());
    for (const Tile& tile : tiles) blocks.emplace_back(tile.offset, tile.size, *task.filter);
    for (const ImageBlock& block : blocks) merge_order.push_back(&block);

    const double pixel_count = static_cast<double>(task.resolution.x()) * task.resolution.y();
    ProgressCounter progress(options, pixel_count * options.spp);
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    Film film(task.resolution);
    RenderResult result;
    const uint32_t pass_size = samples_per_pass(options);

    for (uint32_t first = 0; first < options.spp && !cancelled(options); first += pass_size) {
        const uint32_t count = std::min(pass_size, options.spp - first);
        std::atomic<bool> pass_incomplete{false};
        std::atomic<uint64_t> invalid{0};
        arena.execute([&] {
            tbb::parallel_for(size_t{0}, tiles.size(), [&](size_t i) {
                if (cancelled(options)) {
                    pass_incomplete = true;
                    return;
                }
                blocks[i].clear();
                invalid += render_tile(task, tiles[i], first, count, options.seed, blocks[i]);
                progress.add(static_cast<double>(tiles[i].size.prod()) * count);
            });
        });
        if (pass_incomplete) break;
        arena.execute([&] { film.merge(merge_order); });
        result.spp += count;
        result.invalid_samples += invalid;
    }

    result.image = film.develop(options.with_variance);
    result.partial = result.spp < options.spp;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.samples_per_second = result.seconds > 0 ? pixel_count * result.spp / result.seconds : 0;
    return result;
}

}  // namespace wb
