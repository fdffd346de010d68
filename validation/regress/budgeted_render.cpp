#include "validation/regress/budgeted_render.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <thread>

namespace wb::regress {

RenderFunction prepare_scene_render(const SuiteCase& c, const RenderSpec& spec) {
    std::shared_ptr<Scene> scene = load_scene(c.scene, c.defines);
    if (!spec.integrator.empty()) scene->set_integrator(create_integrator(spec.integrator));
    return [scene](const RenderOptions& options) { return render(*scene, options); };
}

namespace {

// Sets `flag` after `seconds`, or as soon as `cancel` is set (checked every
// 20 ms), unless destroyed first.
class Deadline {
public:
    Deadline(double seconds, std::atomic<bool>& flag, const std::atomic<bool>* cancel)
        : thread_([this, seconds, &flag, cancel] {
              const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
              std::unique_lock lock(mutex_);
              while (!finished_) {
                  if (std::chrono::steady_clock::now() >= end || (cancel && cancel->load())) {
                      flag.store(true);
                      return;
                  }
                  done_.wait_for(lock, std::chrono::milliseconds(20));
              }
          }) {}
    ~Deadline() {
        {
            std::lock_guard lock(mutex_);
            finished_ = true;
        }
        done_.notify_one();
        thread_.join();
    }

private:
    std::mutex mutex_;
    std::condition_variable done_;
    bool finished_ = false;
    std::thread thread_;
};

}  // namespace

RenderResult render_within(const RenderFunction& render, const Budget& budget, uint64_t seed,
                           const std::atomic<bool>* cancel) {
    RenderOptions options;
    options.seed = seed;
    options.with_variance = true;
    if (budget.spp > 0) {
        options.spp = budget.spp;
        options.cancel = cancel;
        return render(options);
    }
    std::atomic<bool> out_of_time{false};
    options.spp = std::numeric_limits<uint32_t>::max() / 2;
    options.spp_per_pass = 1;
    options.cancel = &out_of_time;
    RenderResult result;
    {
        Deadline deadline(budget.seconds, out_of_time, cancel);
        result = render(options);
    }
    // Stopping at the deadline is the plan, not an interruption.
    result.partial = cancel && cancel->load();
    return result;
}

}  // namespace wb::regress
