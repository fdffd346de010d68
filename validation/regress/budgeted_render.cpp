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

// Sets `flag` after `seconds` unless destroyed first.
class Deadline {
public:
    Deadline(double seconds, std::atomic<bool>& flag)
        : thread_([this, seconds, &flag] {
              std::unique_lock lock(mutex_);
              if (!done_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return finished_; }))
                  flag.store(true);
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

RenderResult render_within(const RenderFunction& render, const Budget& budget, uint64_t seed) {
    RenderOptions options;
    options.seed = seed;
    options.with_variance = true;
    if (budget.spp > 0) {
        options.spp = budget.spp;
        return render(options);
    }
    std::atomic<bool> out_of_time{false};
    options.spp = std::numeric_limits<uint32_t>::max() / 2;
    options.spp_per_pass = 1;
    options.cancel = &out_of_time;
    Deadline deadline(budget.seconds, out_of_time);
    RenderResult result = render(options);
    result.partial = false;  // stopping at the deadline is the plan, not an interruption
    return result;
}

}  // namespace wb::regress
