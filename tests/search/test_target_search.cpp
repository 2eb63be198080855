// The search toward a target (search/target_search.h): it closes in on an easy target within a
// small budget, hands back nine that differ, is deterministic whatever the thread count, cancels
// at once, and refuses a budget it cannot run.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <chrono>
#include <thread>

#include <time.h>

#include "evo/breed.h"
#include "evo/descriptor.h"
#include "evo/reset.h"
#include "io/effect_file.h"
#include "search/target_search.h"

using namespace neatfx;

namespace {

/// An easy target: a mutant of a simple (reset) effect of `cls`, drawn apart from any search seed.
evo::EffectAsset easy_target(fx::EffectClass cls) {
    Rng rng(424242);
    const evo::EffectAsset simple = evo::reset_candidates(cls, fx::default_settings(cls), {}, 1, rng)[0];
    evo::BreedSettings b;
    b.strength = 0.5;
    return evo::mutate(simple, b, 7);
}

search::SearchOptions budget(size_t evaluations, uint64_t seed = 1) {
    search::SearchOptions o;
    o.evaluations = evaluations;
    o.seed = seed;
    o.population = 32;
    return o;
}

/// What two results must share to be called the same: every candidate's genome, settings and
/// distance, the figures and the count.
void expect_same(const search::SearchResult& a, const search::SearchResult& b) {
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.best, b.best);
    ASSERT_EQ(a.candidates.size(), b.candidates.size());
    for (size_t k = 0; k < a.candidates.size(); ++k) {
        EXPECT_EQ(a.candidates[k].asset, b.candidates[k].asset) << "candidate " << k;
        EXPECT_EQ(a.candidates[k].distance, b.candidates[k].distance) << "candidate " << k;
    }
}

}  // namespace

TEST(TargetSearch, ClosesMostOfTheWayToAnEasyTargetWithinASmallBudget) {
    // Not all the way to the floor. Since the loop-period gene came in (it changed the draws
    // that make this target), 1000 evaluations close 0.59 of the way, to 5.2 floors above it
    // (600 closed 0.36-0.56 over seeds 1-6); the test holds 1000 to more than half the way and
    // within 6 floors. Deterministic: one seed, a budget in evaluations.
    const evo::EffectAsset target = easy_target(fx::EffectClass::Generic);
    net::ThreadPool pool(2);
    const search::SearchResult r = search::search_toward(target, budget(1000), &pool);
    EXPECT_EQ(r.evaluations, 1000u);
    EXPECT_GT(r.start, 6.0 * r.floor) << "the target is too easy to say anything";
    EXPECT_LT(r.best, 6.0 * r.floor) << "start " << r.start << ", floor " << r.floor;
    EXPECT_GT(search::closed_share(r.start, r.best, r.floor), 0.5);
}

TEST(TargetSearch, TheNineAreClosestFirstAndApartByTheFloor) {
    const evo::EffectAsset target = easy_target(fx::EffectClass::Generic);
    net::ThreadPool pool(2);
    const search::SearchResult r = search::search_toward(target, budget(300), &pool);
    ASSERT_EQ(r.candidates.size(), search::kResults);
    EXPECT_EQ(r.candidates[0].distance, r.best);
    const evo::Descriptor want = evo::describe(target.effect);
    std::vector<evo::Descriptor> d;
    for (size_t k = 0; k < r.candidates.size(); ++k) {
        const auto& c = r.candidates[k];
        if (k > 0) {
            EXPECT_LE(r.candidates[k - 1].distance, c.distance);
        }
        d.push_back(evo::describe(c.asset.effect));
        EXPECT_EQ(evo::descriptor_distance(d.back(), want), c.distance) << "candidate " << k;
        for (size_t j = 0; j < k; ++j)
            EXPECT_GT(evo::descriptor_distance(d[j], d[k]), r.floor) << "candidates " << j << " and " << k;
    }
}

TEST(TargetSearch, TheSameSeedAndEvaluationsGiveTheSameResultOnOneAndTwoThreads) {
    const evo::EffectAsset target = easy_target(fx::EffectClass::Trail);
    net::ThreadPool one(1), two(2);
    const search::SearchResult a = search::search_toward(target, budget(100, 5), &one);
    const search::SearchResult b = search::search_toward(target, budget(100, 5), &two);
    expect_same(a, b);
    const search::SearchResult c = search::search_toward(target, budget(100, 6), &two);
    EXPECT_NE(a.candidates[0].asset, c.candidates[0].asset) << "another seed should search elsewhere";
}

TEST(TargetSearch, EveryClassSearchesAndItsCandidatesSaveAndLoad) {
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto cls = static_cast<fx::EffectClass>(c);
        const search::SearchResult r = search::search_toward(easy_target(cls), budget(40));
        ASSERT_FALSE(r.candidates.empty()) << fx::class_name(cls);
        EXPECT_LE(r.best, r.start) << fx::class_name(cls);
        const evo::EffectAsset& best = r.candidates[0].asset;
        EXPECT_EQ(best.effect->cls, cls);
        const evo::EffectAsset again = io::effect_from_text(io::effect_to_text(best));
        EXPECT_EQ(again.effect, best.effect) << fx::class_name(cls);
    }
}

TEST(TargetSearch, ProgressCountsUpAndACancelFromItStopsAtOnce) {
    const evo::EffectAsset target = easy_target(fx::EffectClass::Generic);
    std::atomic<bool> cancel{false};
    std::vector<size_t> seen;
    search::SearchOptions o = budget(5000);
    const search::SearchResult r = search::search_toward(target, o, nullptr, [&](size_t evaluations, double best) {
        seen.push_back(evaluations);
        EXPECT_TRUE(std::isfinite(best));
        if (seen.size() == 3) cancel = true;
    }, &cancel);
    ASSERT_EQ(seen.size(), 3u);
    EXPECT_EQ(seen[0], static_cast<size_t>(o.population));
    EXPECT_LT(seen[0], seen[1]);
    EXPECT_EQ(r.evaluations, seen[2]) << "nothing is evaluated after the cancel";
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.candidates.size(), search::kResults);
}

/// CPU time of the whole process, seconds.
double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The work a search does after the cancel, in CPU time of all its threads (on a shared machine a
// thread may wait for a core far longer than it works; the wall time only guards against a hang).
TEST(TargetSearch, CancelFromAnotherThreadReturnsWithinAHundredMilliseconds) {
    const evo::EffectAsset target = easy_target(fx::EffectClass::Generic);
    net::ThreadPool pool(2);
    std::atomic<bool> cancel{false};
    search::SearchOptions o;
    o.seconds = 60.0;
    std::chrono::steady_clock::time_point returned;
    double cpu_returned = 0.0;
    std::thread t([&] {
        const search::SearchResult r = search::search_toward(target, o, &pool, {}, &cancel);
        cpu_returned = process_cpu_seconds();
        returned = std::chrono::steady_clock::now();
        EXPECT_TRUE(r.cancelled);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const double cpu_asked = process_cpu_seconds();
    const auto asked = std::chrono::steady_clock::now();
    cancel = true;
    t.join();
    EXPECT_LT(1000.0 * (cpu_returned - cpu_asked), 100.0);
    EXPECT_LT(std::chrono::duration<double>(returned - asked).count(), 2.0);
}

TEST(TargetSearch, ABudgetItCannotRunIsRefusedWithTheReason) {
    search::SearchOptions o;
    EXPECT_EQ(search::validate_search(o), "budget: give a number of evaluations or of seconds");
    o.evaluations = 5;
    EXPECT_EQ(search::validate_search(o), "evaluations: must be 9..10000000, got 5");
    o.evaluations = 9;
    EXPECT_EQ(search::validate_search(o), "");
    o.evaluations = 0;
    for (double s : {-1.0, 0.01, 1e9, std::nan("")}) {
        o.seconds = s;
        EXPECT_EQ(search::validate_search(o).rfind("seconds: must be in [0.1, 3600], got ", 0), 0u) << s;
    }
    o.seconds = 1.0;
    o.population = 1;
    EXPECT_EQ(search::validate_search(o), "population: must be 2..10000");
    EXPECT_THROW(search::search_toward(easy_target(fx::EffectClass::Generic), o), evo::BreedError);
}

TEST(TargetSearch, ClosedShareIsTheWayFromStartToFloor) {
    EXPECT_DOUBLE_EQ(search::closed_share(1.0, 0.55, 0.1), 0.5);
    EXPECT_DOUBLE_EQ(search::closed_share(1.0, 1.0, 0.1), 0.0);
    EXPECT_DOUBLE_EQ(search::closed_share(1.0, 0.1, 0.1), 1.0);
    EXPECT_DOUBLE_EQ(search::closed_share(0.1, 0.1, 0.1), 0.0);
}

TEST(TargetSearch, AnyDistanceCanBeTheFitness) {
    // A target judged by a distance of its own (as a clip is): how far the particle size is
    // from 0.3. The result's distances and floor are that distance's, and it gets close.
    search::TargetDistance fitness;
    fitness.distance = [](const fx::CheckedEffect& e) { return std::abs(double(e->settings.particle_size) - 0.3); };
    fitness.floor = 0.01;
    const evo::EffectAsset like = easy_target(fx::EffectClass::Generic);
    net::ThreadPool pool(2);
    const search::SearchResult r = search::search_toward(like, fitness, budget(400), &pool);
    EXPECT_EQ(r.floor, 0.01);
    EXPECT_EQ(r.evaluations, 400u);
    ASSERT_FALSE(r.candidates.empty());
    for (const auto& c : r.candidates) EXPECT_EQ(c.distance, fitness.distance(c.asset.effect));
    EXPECT_EQ(r.best, r.candidates.front().distance);
    EXPECT_LT(r.best, r.start);
    EXPECT_EQ(r.candidates.front().asset.effect->cls, fx::EffectClass::Generic);
    expect_same(r, search::search_toward(like, fitness, budget(400), &pool));
}
