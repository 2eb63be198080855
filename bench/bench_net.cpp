// Google Benchmark for the network evaluators (the same figures as `neatfx bench net`):
// bench/genomes small/medium/large x tanh/sine hidden, reference and graph walk per particle,
// batched on 1 thread and on all hardware threads; the small genome's hand-written straight-line
// yardstick (research/straight_line.h) on 1 thread. items_per_second = particle evaluations/s.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "io/genome_json.h"
#include "net/batched.h"
#include "net/reference.h"
#include "net/thread_pool.h"
#include "research/graph_walk.h"
#include "research/straight_line.h"

namespace {

using namespace neatfx;

constexpr size_t kParticles = 1 << 20;

/// Genome `index` of small, medium, large with hidden activation tanh (even) or sine (odd).
neat::Genome bench_genome(int64_t which) {
    static const char* names[] = {"small", "medium", "large"};
    neat::Genome g = io::load_genome(std::string(NEATFX_SOURCE_DIR) + "/bench/genomes/" +
                                     names[which / 2] + ".json");
    g.hidden_activation = which % 2 ? neat::Activation::Sine : neat::Activation::Tanh;
    return g;
}

struct Columns {
    std::vector<std::vector<float>> in, out, state;
    std::vector<const float*> in_ptr;
    std::vector<float*> out_ptr, state_ptr;
    Columns(const net::Program& p, size_t n)
        : in(p.num_inputs, std::vector<float>(n)), out(p.num_outputs, std::vector<float>(n)),
          state(p.num_state_slots, std::vector<float>(n)) {
        Rng rng(1);
        for (auto& c : in) {
            for (auto& x : c) x = static_cast<float>(rng.uniform(-1.0, 1.0));
            in_ptr.push_back(c.data());
        }
        for (auto& c : out) out_ptr.push_back(c.data());
        for (auto& c : state) state_ptr.push_back(c.data());
    }
    net::BatchIO io() const { return {in_ptr, out_ptr, state_ptr}; }
};

void label(benchmark::State& state) {
    static const char* names[] = {"small/tanh", "small/sine", "medium/tanh",
                                  "medium/sine", "large/tanh", "large/sine"};
    state.SetLabel(names[state.range(0)]);
}

void BM_Reference(benchmark::State& state) {
    const net::Program p = net::compile(bench_genome(state.range(0)));
    const size_t n = kParticles / 16;
    Columns c(p, n);
    for (auto _ : state) net::reference_evaluate(p, c.io(), n);
    state.SetItemsProcessed(state.iterations() * n);
    label(state);
}

void BM_GraphWalk(benchmark::State& state) {
    const auto walk = net::GraphWalkNetwork::build(bench_genome(state.range(0)));
    const size_t n = kParticles / 16;
    std::vector<std::vector<float>> in(walk.num_inputs, std::vector<float>(n, 0.5f));
    std::vector<std::vector<float>> out(walk.output_index.size(), std::vector<float>(n));
    std::vector<float> values(walk.num_values), x(walk.num_inputs), y(out.size());
    for (auto _ : state) {
        for (size_t i = 0; i < n; ++i) {
            for (size_t k = 0; k < x.size(); ++k) x[k] = in[k][i];
            walk.activate(x, y, values);
            for (size_t o = 0; o < y.size(); ++o) out[o][i] = y[o];
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * n);
    label(state);
}

void batched(benchmark::State& state, size_t threads) {
    const net::Program p = net::compile(bench_genome(state.range(0)));
    Columns c(p, kParticles);
    net::ThreadPool pool(threads);
    net::BatchedNetwork net(p);
    for (auto _ : state) {
        net.evaluate(c.io(), kParticles, &pool);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kParticles);
    label(state);
}

void BM_Batched1Thread(benchmark::State& state) { batched(state, 1); }

/// Small genome only (0: tanh hidden, 1: sine hidden).
void BM_StraightLine1Thread(benchmark::State& state) {
    const net::Program p = net::compile(bench_genome(state.range(0)));
    std::string why;
    const auto straight = research::StraightLineSmall::from(p, &why);
    if (!straight) {
        state.SkipWithError(why.c_str());
        return;
    }
    Columns c(p, kParticles);
    for (auto _ : state) {
        straight->evaluate(c.io(), kParticles);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kParticles);
    label(state);
}
void BM_BatchedAllThreads(benchmark::State& state) { batched(state, 0); }

BENCHMARK(BM_Reference)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GraphWalk)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Batched1Thread)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StraightLine1Thread)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BatchedAllThreads)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
