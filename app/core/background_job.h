// Runs heavy work (sampling, chi2, sweeps, renders) off the UI thread. The UI
// polls: progress() while running, take() once the result is ready. Starting
// a new job cancels the previous one; its result, if it still arrives, is
// dropped.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace wb::gui {

// Handed to the work function: report progress, poll for cancellation.
class JobControl {
public:
    void set_progress(double fraction) { progress_.store(fraction, std::memory_order_relaxed); }
    bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
    // For code that polls a flag itself (the renderer's RenderOptions::cancel).
    const std::atomic<bool>* cancel_flag() const { return &cancelled_; }

private:
    template <typename R>
    friend class BackgroundJob;
    std::atomic<double> progress_{0.0};
    std::atomic<bool> cancelled_{false};
};

template <typename Result>
class BackgroundJob {
public:
    BackgroundJob() = default;
    ~BackgroundJob() { shutdown(); }
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    void start(std::function<Result(JobControl&)> work) {
        cancel();
        reap_finished();
        auto state = std::make_shared<State>();
        current_ = state;
        threads_.push_back({std::thread([state, work = std::move(work)] {
            try {
                Result r = work(state->control);
                std::lock_guard lock(state->mutex);
                state->result = std::move(r);
            } catch (const std::exception& e) {
                std::lock_guard lock(state->mutex);
                state->error = e.what();
            }
            state->done.store(true);
        }), state});
    }

    void cancel() {
        if (current_) current_->control.cancelled_.store(true);
        current_.reset();
    }

    bool running() const { return current_ && !current_->done.load(); }
    double progress() const { return current_ ? current_->control.progress_.load() : 0.0; }

    // The finished result (once), or nullopt while running / when idle.
    std::optional<Result> take() {
        if (!current_ || !current_->done.load()) return std::nullopt;
        std::lock_guard lock(current_->mutex);
        auto r = std::move(current_->result);
        last_error_ = current_->error;
        current_.reset();
        return r;
    }
    // Error message of the last taken job that threw (empty if none).
    const std::string& last_error() const { return last_error_; }

    void shutdown() {
        cancel();
        for (auto& w : threads_) w.thread.join();
        threads_.clear();
    }

private:
    struct State {
        JobControl control;
        std::atomic<bool> done{false};
        std::mutex mutex;
        std::optional<Result> result;
        std::string error;
    };
    struct Worker {
        std::thread thread;
        std::shared_ptr<State> state;
    };
    // Joins workers that have finished, so threads do not pile up.
    void reap_finished() {
        std::erase_if(threads_, [](Worker& w) {
            if (!w.state->done.load()) return false;
            w.thread.join();
            return true;
        });
    }
    std::shared_ptr<State> current_;
    std::vector<Worker> threads_;
    std::string last_error_;
};

}  // namespace wb::gui
