// The thread pool runs every task exactly once, on valid thread ids, run after run.
#include <gtest/gtest.h>

#include <atomic>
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

TEST(ThreadPool, DefaultUsesHardwareThreads) {
    ThreadPool pool;
    EXPECT_GE(pool.size(), 1u);
}

}  // namespace
}  // namespace neatfx::net
