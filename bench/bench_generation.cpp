// Google Benchmark for what the designer waits for (issue 17's latency goal: 50 ms for a new
// generation, 100 ms for a reset, on 2 cores): per class a reset, and the editor's eight
// offspring of one parent 30 generations into a session, plain and listening to a designer
// model fitted to those 30 galleries; the same parent every iteration, a new seed each. The
// second argument is the heap policy: 0 glibc's default trim, 1 fx::keep_freed_heap.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "evo/descriptor.h"
#include "evo/designer_model.h"
#include "evo/variation.h"
#include "fx/heap.h"
#include "net/thread_pool.h"
#include "neat/random.h"

namespace {

using namespace neatfx;

net::ThreadPool& pool() {
    static net::ThreadPool p;  // one thread per core, as the editor
    return p;
}

/// A parent 30 generations into a session of class `cls` (a designer after the reset's last
/// candidate picks the closest each time), and the history of those 30 galleries.
struct Deep {
    evo::EffectAsset parent;
    std::vector<evo::Gallery> history;
};

const Deep& deep(int cls) {
    static std::map<int, Deep> cache;
    if (auto it = cache.find(cls); it != cache.end()) return it->second;
    const auto c = static_cast<fx::EffectClass>(cls);
    Rng rng(17 + static_cast<uint64_t>(cls));
    std::vector<evo::EffectAsset> shown = evo::editor_reset(c, fx::default_settings(c), {}, 9, rng.next(), &pool());
    const evo::Descriptor aim = evo::describe(shown.back().effect);
    Deep d;
    for (int g = 0; g < 30; ++g) {
        evo::Gallery gal;
        size_t best = 0;
        double best_d = 1e300;
        for (size_t i = 0; i < shown.size(); ++i) {
            gal.shown.push_back(evo::describe(shown[i].effect));
            if (const double x = evo::descriptor_distance(gal.shown.back(), aim); x < best_d) best_d = x, best = i;
        }
        gal.picked = {best};
        d.history.push_back(std::move(gal));
        if (d.history.size() > evo::kModelHistory) d.history.erase(d.history.begin());
        const evo::Listening listening = evo::listen_to(d.history);
        d.parent = shown[best];
        std::vector<evo::EffectAsset> next = {d.parent};
        for (auto& k : evo::editor_offspring(std::span(&d.parent, 1), 8, {}, rng.next(), &pool(), &listening))
            next.push_back(std::move(k));
        shown = std::move(next);
    }
    return cache.emplace(cls, std::move(d)).first->second;
}

void heap_policy(const benchmark::State& state) {
    fx::keep_freed_heap(state.range(1) ? fx::kKeptHeap : fx::kDefaultHeapTrim);
}

std::string label(const benchmark::State& state) {
    return std::string(fx::class_name(static_cast<fx::EffectClass>(state.range(0)))) +
           (state.range(1) ? ", heap kept" : ", glibc's trim");
}

void BM_Reset(benchmark::State& state) {
    heap_policy(state);
    const auto c = static_cast<fx::EffectClass>(state.range(0));
    uint64_t seed = 1;
    for (auto _ : state) benchmark::DoNotOptimize(evo::editor_reset(c, fx::default_settings(c), {}, 9, seed++, &pool()));
    state.SetLabel(label(state));
}

void BM_Generation30(benchmark::State& state) {
    const Deep& d = deep(static_cast<int>(state.range(0)));
    heap_policy(state);
    uint64_t seed = 1;
    for (auto _ : state) benchmark::DoNotOptimize(evo::editor_offspring(std::span(&d.parent, 1), 8, {}, seed++, &pool()));
    state.SetLabel(label(state));
}

void BM_Generation30Listening(benchmark::State& state) {
    const Deep& d = deep(static_cast<int>(state.range(0)));
    heap_policy(state);
    uint64_t seed = 1;
    for (auto _ : state) {
        const evo::Listening listening = evo::listen_to(d.history);  // the editor fits it every time
        benchmark::DoNotOptimize(evo::editor_offspring(std::span(&d.parent, 1), 8, {}, seed++, &pool(), &listening));
    }
    state.SetLabel(label(state));
}

void classes(benchmark::internal::Benchmark* b) {
    for (int c = 0; c < fx::kEffectClassCount; ++c)
        for (int kept : {0, 1}) b->Args({c, kept});
}
BENCHMARK(BM_Reset)->Apply(classes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Generation30)->Apply(classes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Generation30Listening)->Apply(classes)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
