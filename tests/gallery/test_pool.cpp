// gallery/pool.h: the bound, the waiters served in the order they came, and a broken
// connection's room handed to a waiter.
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "gallery/pool.h"

namespace neatfx::gallery {
namespace {

using namespace std::chrono_literals;

/// Waits (at most 10 s) until `pool` has `n` threads waiting.
void wait_for_waiters(const Pool<int>& pool, size_t n) {
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (pool.waiting() < n && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(1ms);
    ASSERT_EQ(pool.waiting(), n);
}

TEST(Pool, MakesUpToItsBoundThenReusesWhatComesBack) {
    int made = 0;
    Pool<int> pool(2, [&made] { return std::make_unique<int>(++made); });
    {
        auto a = pool.take();
        auto b = pool.take();
        EXPECT_EQ(*a + *b, 3);
    }
    auto c = pool.take();
    EXPECT_EQ(made, 2);
}

TEST(Pool, AConnectionComingBackGoesToTheOldestWaiterNotToALaterCaller) {
    Pool<int> pool(1, [] { return std::make_unique<int>(7); });
    std::atomic<int> turn{0};
    std::vector<int> order(3, -1);
    std::optional<Pool<int>::Lease> held(pool.take());
    std::vector<std::thread> waiters;
    for (int w = 0; w < 2; ++w) {
        waiters.emplace_back([&, w] {
            auto lease = pool.take();
            order[static_cast<size_t>(w)] = turn++;
            std::this_thread::sleep_for(20ms);
        });
        wait_for_waiters(pool, static_cast<size_t>(w) + 1);  // waiter 0 asks first, then waiter 1
    }
    held.reset();  // back: to waiter 0, though this thread asks again at once
    {
        auto again = pool.take();
        order[2] = turn++;
    }
    for (auto& t : waiters) t.join();
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
}

TEST(Pool, ABrokenConnectionsRoomGoesToTheOldestWaiterAndAFailedMakePassesItOn) {
    std::atomic<int> made{0};
    std::atomic<bool> fail_next{false};
    Pool<int> pool(1, [&] {
        if (fail_next.exchange(false)) throw std::runtime_error("no connection");
        return std::make_unique<int>(++made);
    });
    std::optional<Pool<int>::Lease> held(pool.take());
    std::atomic<bool> first_threw{false};
    std::atomic<int> second_got{0};
    std::thread first([&] {
        try {
            auto lease = pool.take();
        } catch (const std::runtime_error&) {
            first_threw = true;
        }
    });
    wait_for_waiters(pool, 1);
    std::thread second([&] { second_got = *pool.take(); });
    wait_for_waiters(pool, 2);
    fail_next = true;
    held->mark_broken();
    held.reset();  // dropped: the first waiter may make one, its make throws, the second makes one
    first.join();
    second.join();
    EXPECT_TRUE(first_threw);
    EXPECT_EQ(second_got, 2);
    EXPECT_EQ(pool.waiting(), 0u);
}

}  // namespace
}  // namespace neatfx::gallery
