// `neatfx bench net`: the network evaluators on the bench genomes (small, medium, large; tanh
// and sine hidden nodes) over N particles: reference, graph walk and batched on 1 and all threads,
// in evaluations per second, one run. `bench` is the group of every benchmark.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "hwy/targets.h"
#include "io/genome_json.h"
#include "net/batched.h"
#include "net/program.h"
#include "net/reference.h"
#include "net/thread_pool.h"
#include "research/graph_walk.h"

#ifndef NEATFX_SOURCE_DIR
#define NEATFX_SOURCE_DIR "."
#endif

namespace neatfx::cli {

namespace {

struct BenchNetOptions {
    bool json = false;
    size_t threads = 0;            ///< 0 = all hardware threads
    size_t particles = 1000000;
    int repeats = 5;               ///< batched runs per figure; the fastest counts
    std::string genomes = std::string(NEATFX_SOURCE_DIR) + "/bench/genomes";
};

struct Row {
    std::string genome, hidden;
    size_t nodes = 0, connections = 0;
    double reference = 0, graph_walk = 0, batched_1t = 0, batched_nt = 0;  ///< evals/s
    double max_abs_diff = 0;  ///< batched vs reference over all outputs
};

using Clock = std::chrono::steady_clock;

/// Seconds `f` takes, the fastest of `repeats` runs.
template <class F>
double best_seconds(int repeats, F&& f) {
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = Clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return best;
}

/// SoA columns for one program and `count` particles.
struct Columns {
    std::vector<std::vector<float>> in, out, state;
    std::vector<const float*> in_ptr;
    std::vector<float*> out_ptr, state_ptr;
    Columns(const net::Program& p, size_t count, Rng& rng)
        : in(p.num_inputs, std::vector<float>(count)),
          out(p.num_outputs, std::vector<float>(count)),
          state(p.num_state_slots, std::vector<float>(count)) {
        for (auto& c : in) {
            for (auto& x : c) x = static_cast<float>(rng.uniform(-1.0, 1.0));
            in_ptr.push_back(c.data());
        }
        for (auto& c : out) out_ptr.push_back(c.data());
        for (auto& c : state) state_ptr.push_back(c.data());
    }
    net::BatchIO io() const { return {in_ptr, out_ptr, state_ptr}; }
};

Row measure(const std::string& name, neat::Genome genome, neat::Activation hidden,
            const BenchNetOptions& opt, net::ThreadPool& pool) {
    genome.hidden_activation = hidden;
    const net::Program program = net::compile(genome);
    const net::GraphWalkNetwork walk = net::GraphWalkNetwork::build(genome);
    const size_t n = opt.particles;
    Rng rng(12345);
    Columns ref(program, n, rng), bat = ref;
    bat.in_ptr.clear();
    bat.out_ptr.clear();
    bat.state_ptr.clear();
    for (auto& c : bat.in) bat.in_ptr.push_back(c.data());
    for (auto& c : bat.out) bat.out_ptr.push_back(c.data());
    for (auto& c : bat.state) bat.state_ptr.push_back(c.data());

    Row row;
    row.genome = name;
    row.hidden = std::string(neat::activation_name(hidden));
    row.nodes = program.nodes.size();
    row.connections = program.num_edges();

    const double t_ref = best_seconds(1, [&] { net::reference_evaluate(program, ref.io(), n); });
    std::vector<float> values(walk.num_values), in(walk.num_inputs),
        out(walk.output_index.size());
    std::vector<float> walk_out(n);
    const double t_walk = best_seconds(1, [&] {
        for (size_t i = 0; i < n; ++i) {
            for (size_t c = 0; c < in.size(); ++c) in[c] = ref.in[c][i];
            walk.activate(in, out, values);
            for (size_t o = 0; o < out.size(); ++o) ref.out[o][i] = out[o];
        }
    });
    net::reference_evaluate(program, ref.io(), n);  // the truth again (graph walk overwrote it)

    net::BatchedNetwork batched(program);
    batched.evaluate(bat.io(), n, nullptr);  // warm: page in the output columns
    const double t_1 = best_seconds(opt.repeats, [&] { batched.evaluate(bat.io(), n, nullptr); });
    batched.evaluate(bat.io(), n, &pool);
    const double t_n = best_seconds(opt.repeats, [&] { batched.evaluate(bat.io(), n, &pool); });

    for (uint32_t o = 0; o < program.num_outputs; ++o)
        for (size_t i = 0; i < n; ++i)
            row.max_abs_diff = std::max(
                row.max_abs_diff, static_cast<double>(std::fabs(bat.out[o][i] - ref.out[o][i])));
    row.reference = n / t_ref;
    row.graph_walk = n / t_walk;
    row.batched_1t = n / t_1;
    row.batched_nt = n / t_n;
    return row;
}

int run_bench_net(const BenchNetOptions& opt) {
    if (opt.particles == 0) throw CLI::ValidationError("--particles", "must be at least 1");
    net::ThreadPool pool(opt.threads);
    const std::string target = hwy::TargetName(hwy::SupportedAndGeneratedTargets().front());
    std::vector<Row> rows;
    for (const char* name : {"small", "medium", "large"}) {
        const auto path = std::filesystem::path(opt.genomes) / (std::string(name) + ".json");
        const neat::Genome genome = io::load_genome(path);
        for (neat::Activation hidden : {neat::Activation::Tanh, neat::Activation::Sine})
            rows.push_back(measure(name, genome, hidden, opt, pool));
    }

    if (opt.json) {
        nlohmann::json results = nlohmann::json::array();
        for (const Row& r : rows)
            results.push_back({{"genome", r.genome},
                               {"hidden_activation", r.hidden},
                               {"nodes", r.nodes},
                               {"connections", r.connections},
                               {"reference_evals_per_s", r.reference},
                               {"graph_walk_evals_per_s", r.graph_walk},
                               {"batched_1_thread_evals_per_s", r.batched_1t},
                               {"batched_threads_evals_per_s", r.batched_nt},
                               {"batched_vs_graph_walk", r.batched_1t / r.graph_walk},
                               {"batched_threads_vs_graph_walk", r.batched_nt / r.graph_walk},
                               {"threads_vs_one_thread", r.batched_nt / r.batched_1t},
                               {"max_abs_diff_vs_reference", r.max_abs_diff}});
        const nlohmann::json doc = {{"benchmark", "net"},
                                    {"particles", opt.particles},
                                    {"threads", pool.size()},
                                    {"simd_target", target},
                                    {"results", results}};
        std::printf("%s\n", doc.dump(2).c_str());
        return 0;
    }
    std::printf("neatfx bench net: %zu particles, %zu threads, SIMD target %s\n", opt.particles,
                pool.size(), target.c_str());
    std::printf("figures in million particle evaluations per second (M/s)\n\n");
    std::printf("%-7s %-5s %5s %5s %10s %10s %10s %10s %9s %7s %8s\n", "genome", "hidden",
                "nodes", "edges", "reference", "graph walk", "batched 1t", "batched Nt",
                "1t/walk", "Nt/1t", "max diff");
    for (const Row& r : rows)
        std::printf("%-7s %-6s %4zu %5zu %10.2f %10.2f %10.1f %10.1f %8.1fx %6.2fx %8.1e\n",
                    r.genome.c_str(), r.hidden.c_str(), r.nodes, r.connections,
                    r.reference / 1e6, r.graph_walk / 1e6, r.batched_1t / 1e6,
                    r.batched_nt / 1e6, r.batched_1t / r.graph_walk, r.batched_nt / r.batched_1t,
                    r.max_abs_diff);
    std::printf("\n(N = %zu threads; 1t/walk = batched on one thread over the graph walk; "
                "max diff = batched vs reference, all outputs)\n",
                pool.size());
    return 0;
}

}  // namespace

void register_bench(CLI::App& app) {
    CLI::App* bench = app.add_subcommand("bench", "Measure the hot paths");
    bench->require_subcommand(1);
    auto opt = std::make_shared<BenchNetOptions>();
    CLI::App* net = bench->add_subcommand(
        "net", "Network evaluators on bench/genomes: reference, graph walk, batched SIMD");
    net->add_flag("--json", opt->json, "Print one JSON object instead of a table");
    net->add_option("--threads", opt->threads, "Threads for the multi-threaded run (0 = all)")
        ->capture_default_str();
    net->add_option("--particles", opt->particles, "Particles per evaluation")
        ->capture_default_str();
    net->add_option("--repeats", opt->repeats, "Batched runs per figure (the fastest counts)")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    net->add_option("--genomes", opt->genomes, "Folder with small/medium/large.json")
        ->capture_default_str();
    net->callback([opt] {
        try {
            run_bench_net(*opt);
        } catch (const io::GenomeJsonError& e) {
            std::fprintf(stderr, "neatfx bench net: %s\n", e.what());
            throw CLI::RuntimeError(1);
        }
    });
    register_bench_sim(*bench);
    register_bench_variety(*bench);
    register_bench_evolve(*bench);
    register_bench_evolve_to(*bench);
    register_bench_gpu(*bench);
    register_bench_serve(*bench);
}

}  // namespace neatfx::cli
