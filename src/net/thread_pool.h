// A small fork-join pool of persistent worker threads for data-parallel loops; the caller's thread
// takes part as thread 0 and nothing is allocated per run. Which thread runs which task varies:
// each task's result must not depend on it. A task that throws stops the run's remaining tasks;
// run() still waits for every worker, then rethrows the first exception on the caller.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace neatfx::net {

class ThreadPool {
public:
    /// `num_threads` threads in all, the caller included (0 = std::thread::hardware_concurrency).
    explicit ThreadPool(size_t num_threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    /// Threads taking part in a run, the caller included (>= 1).
    size_t size() const { return workers_.size() + 1; }

    /// Calls f(task, thread) once for each task in [0, num_tasks), thread in [0, size()), and
    /// returns when all are done. Not reentrant: one run at a time per pool. If tasks throw, the
    /// tasks not yet started are skipped, and the first exception is rethrown once every thread
    /// has left the run (no task runs after run() returns or throws).
    template <class F>
    void run(size_t num_tasks, F&& f) {
        auto call = [](void* ctx, size_t task, size_t thread) {
            (*static_cast<std::remove_reference_t<F>*>(ctx))(task, thread);
        };
        run_erased(num_tasks, call, &f);
    }

private:
    using TaskFn = void (*)(void*, size_t, size_t);
    void run_erased(size_t num_tasks, TaskFn fn, void* ctx);
    void work(size_t thread);
    void drain(size_t thread);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;  ///< workers wait here for a new generation
    std::condition_variable done_;  ///< the caller waits here for the workers to finish
    uint64_t generation_ = 0;       ///< bumped per run (guarded by mutex_)
    size_t busy_ = 0;               ///< workers still in the current run (guarded by mutex_)
    bool stop_ = false;
    TaskFn fn_ = nullptr;
    void* ctx_ = nullptr;
    size_t num_tasks_ = 0;
    std::atomic<size_t> next_{0};
    std::exception_ptr error_;  ///< the run's first exception (guarded by mutex_)
};

}  // namespace neatfx::net
