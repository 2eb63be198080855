// Google Benchmark for the behaviour descriptor (evo/descriptor.h), which
// guided variation runs for every pool candidate: one candidate of a reset pool, per class, one core.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "evo/descriptor.h"
#include "evo/reset.h"
#include "neat/random.h"

namespace {

using namespace neatfx;

/// 40 random candidates of class `cls` as a reset draws them (its pool size).
const std::vector<evo::EffectAsset>& pool_of(int cls) {
    static std::vector<evo::EffectAsset> pools[4];
    auto& p = pools[cls];
    if (p.empty()) {
        Rng rng(7);
        const auto c = static_cast<fx::EffectClass>(cls);
        p = evo::reset_candidates(c, fx::default_settings(c), {}, 40, rng, false);
    }
    return p;
}

/// One describe() per iteration, cycling over the pool: the cost per candidate.
void BM_Describe(benchmark::State& state) {
    const auto& pool = pool_of(static_cast<int>(state.range(0)));
    size_t i = 0;
    for (auto _ : state) {
        evo::Descriptor d = evo::describe(pool[i++ % pool.size()].effect);
        benchmark::DoNotOptimize(d);
    }
    state.SetLabel(std::string(fx::class_name(static_cast<fx::EffectClass>(state.range(0)))));
}
BENCHMARK(BM_Describe)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
