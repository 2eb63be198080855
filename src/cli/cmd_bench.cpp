// `neatfx bench net`: the network evaluators on the bench genomes (small, medium, large; tanh
// and sine hidden nodes) over N particles: reference, graph walk and batched on 1 and all threads,
// and for the small genome the hand-written straight-line yardstick (research/straight_line.h),
// in evaluations per second, one run. `bench` is the group of every benchmark.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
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
#include "research/straight_line.h"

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
    bool avx2 = false;             ///< cap the SIMD target at AVX2 (no AVX-512)
    std::string genomes = std::string(NEATFX_SOURCE_DIR) + "/bench/genomes";
};

struct Row {
    std::string genome, hidden;
    size_t nodes = 0, connections = 0;
    double reference = 0, graph_walk = 0, batched_1t = 0, batched_nt = 0;  ///< evals/s
    double max_abs_diff = 0;  ///< batched vs reference over all outputs
    double straight_1t = 0, straight_nt = 0;  ///< the straight-line yardstick (small only), evals/s
    double batched_vs_straight = 0;           ///< batched 1t / straight-line 1t, alternated runs
    bool straight_exact = false;              ///< its outputs equal the reference's, bit for bit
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
    row.reference = n / t_ref;
    row.graph_walk = n / t_walk;
    row.batched_1t = n / t_1;
    row.batched_nt = n / t_n;

    if (const auto straight = research::StraightLineSmall::from(program)) {
        Columns sl = bat;
        sl.in_ptr.clear();
        sl.out_ptr.clear();
        for (auto& c : sl.in) sl.in_ptr.push_back(c.data());
        for (auto& c : sl.out) sl.out_ptr.push_back(c.data());
        straight->evaluate(sl.io(), n, nullptr);
        // Alternated with the batched runs, the fastest of each counts: on a shared machine
        // both see the same quiet moments, so their ratio is steadier than either figure.
        double s1 = 1e300, b1 = 1e300;
        for (int r = 0; r < opt.repeats; ++r) {
            s1 = std::min(s1, best_seconds(1, [&] { straight->evaluate(sl.io(), n, nullptr); }));
            b1 = std::min(b1, best_seconds(1, [&] { batched.evaluate(bat.io(), n, nullptr); }));
        }
        row.straight_1t = n / s1;
        row.batched_vs_straight = s1 / b1;
        row.straight_nt = n / best_seconds(opt.repeats, [&] { straight->evaluate(sl.io(), n, &pool); });
        row.straight_exact = true;
        for (uint32_t o = 0; o < program.num_outputs; ++o)
            row.straight_exact = row.straight_exact &&
                                 std::memcmp(sl.out[o].data(), ref.out[o].data(), n * sizeof(float)) == 0;
    }
    for (uint32_t o = 0; o < program.num_outputs; ++o)
        for (size_t i = 0; i < n; ++i)
            row.max_abs_diff = std::max(
                row.max_abs_diff, static_cast<double>(std::fabs(bat.out[o][i] - ref.out[o][i])));
    return row;
}

int run_bench_net(const BenchNetOptions& opt) {
    if (opt.particles == 0) throw CLI::ValidationError("--particles", "must be at least 1");
    net::ThreadPool pool(opt.threads);
    if (opt.avx2) hwy::DisableTargets(HWY_AVX3 | HWY_AVX3_DL);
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
        for (size_t k = 0; k < rows.size(); ++k) {
            const Row& r = rows[k];
            if (r.straight_1t == 0) continue;
            results[k]["straight_line_1_thread_evals_per_s"] = r.straight_1t;
            results[k]["straight_line_threads_evals_per_s"] = r.straight_nt;
            results[k]["straight_line_bit_identical_to_reference"] = r.straight_exact;
            results[k]["batched_vs_straight_line"] = r.batched_vs_straight;
        }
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
    for (const Row& r : rows)
        if (r.straight_1t > 0)
            std::printf("\n%s/%s, hand-written straight-line SIMD: %.1f M/s on 1 thread, %.1f M/s on "
                        "%zu (%s the reference); batched 1t / straight-line 1t (alternated runs) = %.2fx",
                        r.genome.c_str(), r.hidden.c_str(), r.straight_1t / 1e6, r.straight_nt / 1e6,
                        pool.size(), r.straight_exact ? "bit-identical to" : "DIFFERS from",
                        r.batched_vs_straight);
    std::printf("\n\n(N = %zu threads; 1t/walk = batched on one thread over the graph walk; "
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
    net->add_flag("--avx2", opt->avx2, "Cap the SIMD target at AVX2, to compare with AVX-512 on one machine");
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
