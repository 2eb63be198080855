// Google Benchmark for the simulation step (the same figures as `neatfx bench sim`): one
// internal step of a steady-state system per iteration, for each class, the small and medium
// bench genomes, 100k and 1M elements, 1 thread and all threads; and the editor's frame (nine
// generic systems of 10k particles through step_systems). items_per_second = element updates/s.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "fx/system.h"
#include "io/genome_json.h"
#include "net/thread_pool.h"
#include "research/sim_bench_setup.h"

namespace {

using namespace neatfx;

const neat::Genome& bench_genome(int64_t which) {
    static const neat::Genome small =
        io::load_genome(std::string(NEATFX_SOURCE_DIR) + "/bench/genomes/small.json");
    static const neat::Genome medium =
        io::load_genome(std::string(NEATFX_SOURCE_DIR) + "/bench/genomes/medium.json");
    return which == 0 ? small : medium;
}

net::ThreadPool& all_threads() {
    static net::ThreadPool pool(0);
    return pool;
}

/// Args: class (0..3), genome (0 small, 1 medium), elements, threads (1 or 0 = all).
void BM_Step(benchmark::State& state) {
    const auto cls = static_cast<fx::EffectClass>(state.range(0));
    fx::System sys(research::bench_effect(cls, bench_genome(state.range(1)),
                                          static_cast<size_t>(state.range(2))),
                   7);
    sys.prefill();
    net::ThreadPool* pool = state.range(3) == 1 ? nullptr : &all_threads();
    sys.step_fixed(pool);
    size_t updates = 0;
    for (auto _ : state) {
        updates += sys.element_count();
        sys.step_fixed(pool);
    }
    state.SetItemsProcessed(static_cast<int64_t>(updates));
    state.SetLabel(std::string(fx::class_name(cls)) + "/" +
                   (state.range(1) == 0 ? "small" : "medium") + "/" +
                   (pool ? std::to_string(pool->size()) : "1") + "t");
}

void StepArgs(benchmark::internal::Benchmark* b) {
    for (int cls = 0; cls < 4; ++cls)
        for (int genome = 0; genome < 2; ++genome)
            for (int64_t n : {100000, 1000000})
                for (int threads : {1, 0}) b->Args({cls, genome, n, threads});
}

void BM_EditorFrame(benchmark::State& state) {
    std::vector<std::unique_ptr<fx::System>> owned;
    std::vector<fx::System*> systems;
    for (int i = 0; i < 9; ++i) {
        owned.push_back(std::make_unique<fx::System>(
            research::bench_effect(fx::EffectClass::Generic, bench_genome(0), 10000), 1000 + i));
        owned.back()->prefill();
        systems.push_back(owned.back().get());
    }
    net::ThreadPool* pool = state.range(0) == 1 ? nullptr : &all_threads();
    for (auto _ : state) fx::step_systems(systems, fx::kFixedStep, pool);
    state.SetItemsProcessed(state.iterations() * 90000);
}

}  // namespace

BENCHMARK(BM_Step)->Apply(StepArgs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EditorFrame)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond)->UseRealTime();

BENCHMARK_MAIN();
