// Fork-join thread pool: see net/thread_pool.h.
#include "net/thread_pool.h"

#include <algorithm>
#include <utility>

namespace neatfx::net {

ThreadPool::ThreadPool(size_t num_threads) {
    if (num_threads == 0) num_threads = std::max(1u, std::thread::hardware_concurrency());
    workers_.reserve(num_threads - 1);
    for (size_t t = 1; t < num_threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
}

void ThreadPool::drain(size_t thread) {
    for (;;) {
        const size_t task = next_.fetch_add(1, std::memory_order_relaxed);
        if (task >= num_tasks_) return;
        try {
            fn_(ctx_, task, thread);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
            next_.store(num_tasks_, std::memory_order_relaxed);  // skip the tasks not started
        }
    }
}

void ThreadPool::run_erased(size_t num_tasks, TaskFn fn, void* ctx) {
    if (num_tasks == 0) return;
    if (workers_.empty() || num_tasks == 1) {
        for (size_t t = 0; t < num_tasks; ++t) fn(ctx, t, 0);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        fn_ = fn;
        ctx_ = ctx;
        num_tasks_ = num_tasks;
        next_.store(0, std::memory_order_relaxed);
        busy_ = workers_.size();
        error_ = nullptr;
        ++generation_;
    }
    wake_.notify_all();
    drain(0);  // never throws: a task's exception is kept in error_
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void ThreadPool::work(size_t thread) {
    uint64_t seen = 0;
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
        }
        drain(thread);
        std::lock_guard lock(mutex_);
        if (--busy_ == 0) done_.notify_one();
    }
}

}  // namespace neatfx::net
