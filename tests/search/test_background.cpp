// The background search (search/background.h): its result is search_toward's with the same
// options, its progress counts up where another thread reads it, a cancel ends it with nothing
// more done, and a failure comes back as a message.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "evo/reset.h"
#include "search/background.h"
#include "search/target_search.h"

using namespace neatfx;

namespace {

evo::EffectAsset some_target() {
    Rng rng(99);
    return evo::reset_candidates(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic), {}, 1, rng)[0];
}

}  // namespace

TEST(BackgroundSearch, GivesWhatTheSearchGivesOnThisThread) {
    search::SearchOptions o;
    o.evaluations = 120;
    o.seed = 3;
    const search::SearchResult here = search::search_toward(some_target(), o);
    search::BackgroundSearch job(some_target(), o, 2);
    job.wait();
    ASSERT_TRUE(job.finished());
    ASSERT_EQ(job.error(), "");
    const search::SearchResult& there = job.result();
    EXPECT_FALSE(there.cancelled);
    EXPECT_EQ(there.evaluations, here.evaluations);
    EXPECT_EQ(job.evaluations(), here.evaluations);
    EXPECT_EQ(job.best(), here.best);
    EXPECT_EQ(job.fraction(), 1.0);
    ASSERT_EQ(there.candidates.size(), here.candidates.size());
    for (size_t k = 0; k < here.candidates.size(); ++k) EXPECT_EQ(there.candidates[k].asset, here.candidates[k].asset) << k;
}

TEST(BackgroundSearch, ACancelWhileItRunsEndsItCancelled) {
    search::SearchOptions o;
    o.seconds = 600.0;
    search::BackgroundSearch job(some_target(), o, 2);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (job.evaluations() == 0 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_GT(job.evaluations(), 0u) << "no progress was reported";
    EXPECT_TRUE(std::isfinite(job.best()));
    EXPECT_GT(job.fraction(), 0.0);
    EXPECT_LT(job.fraction(), 1.0);
    EXPECT_FALSE(job.finished());
    job.cancel();
    EXPECT_TRUE(job.cancelling());
    job.wait();
    EXPECT_EQ(job.error(), "");
    EXPECT_TRUE(job.result().cancelled);
    EXPECT_LT(job.result().seconds, 600.0);
}

TEST(BackgroundSearch, AFailureIsItsMessage) {
    search::BackgroundSearch job(some_target(), search::SearchOptions{}, 1);  // no budget
    job.wait();
    EXPECT_EQ(job.error(), "search: budget: give a number of evaluations or of seconds");
}

TEST(BackgroundSearch, DestroyedWhileRunningItStopsAndJoins) {
    search::SearchOptions o;
    o.seconds = 600.0;
    const auto t0 = std::chrono::steady_clock::now();
    { search::BackgroundSearch job(some_target(), o, 2); }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
}
