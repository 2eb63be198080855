// The thread pool runs every task exactly once, on valid thread ids, run after run; a task that
// throws (on the caller or on a worker) ends the run cleanly and the exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "net/thread_pool.h"

namespace neatfx::net {
namespace {

TEST(ThreadPool, RunsEveryTaskOnceAcrossManyRuns) {
    for (size_t threads : {1u, 2u, 3u, 5u}) {
        ThreadPool pool(threads);
        EXPECT_EQ(pool.size(), threads);
        for (size_t run = 0; run < 200; ++run) {
            const size_t n = run % 37;
            std::vector<std::atomic<int>> hits(n);
            std::atomic<bool> bad_thread{false};
            pool.run(n, [&](size_t task, size_t thread) {
                hits[task].fetch_add(1);
                if (thread >= pool.size()) bad_thread = true;
            });
            for (size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
            EXPECT_FALSE(bad_thread.load());
        }
    }
}

// Throws from the first task that runs on a thread `throws_on` says, after every thread has had
// time to take a task; checks that run() rethrows it only once no task is running any more, that
// no task starts afterwards, and that the pool still runs every task of the next run once.
void expect_clean_throw(size_t threads, bool (*throws_on)(size_t thread)) {
    ThreadPool pool(threads);
    std::atomic<int> running{0}, started{0};
    std::atomic<bool> thrown{false};
    auto task = [&](size_t, size_t thread) {
        running.fetch_add(1);
        started.fetch_add(1);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        if (throws_on(thread) && !thrown.exchange(true)) {
            running.fetch_sub(1);
            throw std::runtime_error("task failed");
        }
        running.fetch_sub(1);
    };
    try {
        pool.run(400, task);
        FAIL() << "run() returned without the task's exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "task failed");
        EXPECT_EQ(running.load(), 0) << "run() threw while tasks were still running";
    }
    const int after = started.load();
    EXPECT_LT(after, 400) << "the tasks not started were still run";
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(started.load(), after) << "a task started after run() threw";

    std::vector<std::atomic<int>> hits(50);
    pool.run(hits.size(), [&](size_t t, size_t) { hits[t].fetch_add(1); });
    for (size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].load(), 1) << i;
}

TEST(ThreadPool, TaskThrowingOnTheCallerIsRethrownAfterTheWorkersStop) {
    expect_clean_throw(3, [](size_t thread) { return thread == 0; });
}

TEST(ThreadPool, TaskThrowingOnAWorkerIsRethrownOnTheCaller) {
    expect_clean_throw(3, [](size_t thread) { return thread != 0; });
}

TEST(ThreadPool, TaskThrowingWithoutWorkersStopsTheRun) {
    expect_clean_throw(1, [](size_t) { return true; });
}

TEST(ThreadPool, DefaultUsesHardwareThreads) {
    ThreadPool pool;
    EXPECT_GE(pool.size(), 1u);
}

}  // namespace
}  // namespace neatfx::net
