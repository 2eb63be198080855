// `neatfx bench sim`: the simulation step at steady state per class, bench genome, 100k and 1M
// elements, on 1 thread and on all, beside the network alone (the small genome's hand-written
// straight-line SIMD form, research/straight_line.h, timed right after each step figure at the
// same count and threads); then the editor's frame of nine systems. One run, ~1 minute.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "fx/effect_class.h"
#include "fx/system.h"
#include "hwy/targets.h"
#include "io/genome_json.h"
#include "neat/random.h"
#include "net/thread_pool.h"
#include "research/sim_bench_setup.h"
#include "research/straight_line.h"

#ifndef NEATFX_SOURCE_DIR
#define NEATFX_SOURCE_DIR "."
#endif

namespace neatfx::cli {

namespace {

struct BenchSimOptions {
    bool json = false;
    size_t threads = 0;         ///< 0 = all hardware threads
    double seconds = 0.25;      ///< measuring time per figure (after warm-up)
    bool avx2 = false;          ///< cap the SIMD target at AVX2 (no AVX-512)
    std::string genomes = std::string(NEATFX_SOURCE_DIR) + "/bench/genomes";
};

struct Row {
    std::string cls, genome;
    size_t elements = 0, threads = 0;
    double updates_per_s = 0;
    double network_alone_per_s = 0;  ///< the straight-line network over as many lanes (small genome)
};

struct EditorFrame {
    size_t systems = 9, particles = 10000, threads = 0;
    double median_ms = 0, best_ms = 0;
};

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Element updates per second of `sys` stepping on `pool` (nullptr: one thread): the best of
/// three batches of about opt.seconds / 3 each, after two warm-up steps.
double measure(fx::System& sys, net::ThreadPool* pool, double seconds) {
    for (int i = 0; i < 2; ++i) sys.step_fixed(pool);
    double best = 0;
    for (int batch = 0; batch < 3; ++batch) {
        size_t updates = 0;
        const auto t0 = Clock::now();
        do {
            updates += sys.element_count();
            sys.step_fixed(pool);
        } while (seconds_since(t0) < seconds / 3);
        best = std::max(best, updates / seconds_since(t0));
    }
    return best;
}

/// Evaluations per second of the straight-line network over `lanes` random inputs in [-1, 1],
/// measured as `measure` measures a step.
double measure_network_alone(const research::StraightLineSmall& net, size_t lanes,
                             net::ThreadPool* pool, double seconds) {
    Rng rng(5);
    std::vector<std::vector<float>> in(4, std::vector<float>(lanes)), out(6, std::vector<float>(lanes));
    std::vector<const float*> in_ptr;
    std::vector<float*> out_ptr;
    for (auto& c : in) {
        for (float& x : c) x = static_cast<float>(rng.uniform(-1.0, 1.0));
        in_ptr.push_back(c.data());
    }
    for (auto& c : out) out_ptr.push_back(c.data());
    const net::BatchIO io{in_ptr, out_ptr, {}};
    net.evaluate(io, lanes, pool);
    double best = 0;
    for (int batch = 0; batch < 3; ++batch) {
        size_t evaluations = 0;
        const auto t0 = Clock::now();
        do {
            net.evaluate(io, lanes, pool);
            evaluations += lanes;
        } while (seconds_since(t0) < seconds / 3);
        best = std::max(best, evaluations / seconds_since(t0));
    }
    return best;
}

EditorFrame measure_editor(const neat::Genome& small, net::ThreadPool* pool, size_t threads) {
    EditorFrame f;
    f.threads = threads;
    std::vector<std::unique_ptr<fx::System>> owned;
    std::vector<fx::System*> systems;
    for (size_t i = 0; i < f.systems; ++i) {
        owned.push_back(std::make_unique<fx::System>(
            research::bench_effect(fx::EffectClass::Generic, small, f.particles), 1000 + i));
        owned.back()->prefill();
        systems.push_back(owned.back().get());
    }
    std::vector<double> ms;
    for (int frame = 0; frame < 260; ++frame) {
        const auto t0 = Clock::now();
        fx::step_systems(systems, fx::kFixedStep, pool);
        if (frame >= 20) ms.push_back(1e3 * seconds_since(t0));
    }
    std::sort(ms.begin(), ms.end());
    f.median_ms = ms[ms.size() / 2];
    f.best_ms = ms.front();
    return f;
}

int run_bench_sim(const BenchSimOptions& opt) {
    net::ThreadPool pool(opt.threads);
    if (opt.avx2) hwy::DisableTargets(HWY_AVX3 | HWY_AVX3_DL);
    const std::string target = hwy::TargetName(hwy::SupportedAndGeneratedTargets().front());
    std::vector<Row> rows;
    neat::Genome small;
    for (const char* name : {"small", "medium"}) {
        const neat::Genome g =
            io::load_genome(std::filesystem::path(opt.genomes) / (std::string(name) + ".json"));
        if (std::string(name) == "small") small = g;
        for (const fx::EffectClass cls : fx::kEffectClasses) {
            for (size_t n : {size_t{100000}, size_t{1000000}}) {
                fx::System sys(research::bench_effect(cls, g, n), 7);
                sys.prefill();
                const auto alone = research::StraightLineSmall::from(sys.program());
                for (net::ThreadPool* p : {static_cast<net::ThreadPool*>(nullptr), &pool}) {
                    Row r;
                    r.cls = std::string(fx::class_name(cls));
                    r.genome = name;
                    r.threads = p ? p->size() : 1;
                    r.updates_per_s = measure(sys, p, opt.seconds);
                    r.elements = sys.element_count();
                    if (alone) r.network_alone_per_s = measure_network_alone(*alone, r.elements, p, opt.seconds);
                    rows.push_back(r);
                }
            }
        }
    }
    const EditorFrame one = measure_editor(small, nullptr, 1);
    const EditorFrame all = measure_editor(small, &pool, pool.size());

    const Row* generic_small_1m = nullptr;
    const Row* generic_small_100k = nullptr;
    for (const Row& r : rows)
        if (r.cls == "generic" && r.genome == "small" && r.threads == pool.size())
            (r.elements >= 500000 ? generic_small_1m : generic_small_100k) = &r;

    if (opt.json) {
        nlohmann::json results = nlohmann::json::array();
        for (const Row& r : rows) {
            results.push_back({{"class", r.cls},
                               {"genome", r.genome},
                               {"elements", r.elements},
                               {"threads", r.threads},
                               {"updates_per_s", r.updates_per_s},
                               {"ns_per_update", 1e9 / r.updates_per_s}});
            if (r.network_alone_per_s > 0) {
                results.back()["network_alone_per_s"] = r.network_alone_per_s;
                results.back()["step_vs_network_alone"] = r.updates_per_s / r.network_alone_per_s;
            }
        }
        auto frame = [](const EditorFrame& f) {
            return nlohmann::json{{"systems", f.systems},         {"particles_each", f.particles},
                                  {"threads", f.threads},         {"median_ms", f.median_ms},
                                  {"best_ms", f.best_ms}};
        };
        const nlohmann::json doc = {
            {"benchmark", "sim"},
            {"threads", pool.size()},
            {"simd_target", target},
            {"fixed_step_s", fx::kFixedStep},
            {"results", results},
            {"editor_frame", nlohmann::json::array({frame(one), frame(all)})},
            {"targets",
             {{"generic_small_all_threads_updates_per_s_min", 150e6},
              {"generic_small_100k_all_threads_updates_per_s",
               generic_small_100k ? generic_small_100k->updates_per_s : 0.0},
              {"generic_small_1m_all_threads_updates_per_s",
               generic_small_1m ? generic_small_1m->updates_per_s : 0.0},
              {"editor_frame_ms_max", 4.0},
              {"editor_frame_median_ms", all.median_ms}}}};
        std::printf("%s\n", doc.dump(2).c_str());
        return 0;
    }
    std::printf("neatfx bench sim: %zu threads, SIMD target %s, internal step %.4f s\n",
                pool.size(), target.c_str(), fx::kFixedStep);
    std::printf("element updates per second at steady state (M/s; particle, control point or "
                "corner = one)\n\n");
    std::printf("%-8s %-7s %9s %8s %12s %10s %13s %10s\n", "class", "genome", "elements", "threads",
                "updates M/s", "ns/update", "net alone M/s", "step/net");
    for (const Row& r : rows) {
        std::printf("%-8s %-7s %9zu %8zu %12.1f %10.2f", r.cls.c_str(), r.genome.c_str(),
                    r.elements, r.threads, r.updates_per_s / 1e6, 1e9 / r.updates_per_s);
        if (r.network_alone_per_s > 0)
            std::printf(" %13.1f %9.2fx", r.network_alone_per_s / 1e6,
                        r.updates_per_s / r.network_alone_per_s);
        std::printf("\n");
    }
    std::printf("\n(net alone: the small genome's hand-written straight-line SIMD network over as "
                "many lanes, timed after the step; the plane's network differs)\n");
    std::printf("\neditor frame: %zu generic systems x %zu particles, step_systems, small genome\n",
                one.systems, one.particles);
    for (const EditorFrame* f : {&one, &all})
        std::printf("  %zu thread(s): median %.3f ms, best %.3f ms\n", f->threads, f->median_ms,
                    f->best_ms);
    std::printf("\ntargets: generic/small on %zu threads >= 150 M/s: 100k %.1f M/s, 1M %.1f M/s;"
                " nine x 10k < 4 ms: %.3f ms\n",
                pool.size(), generic_small_100k ? generic_small_100k->updates_per_s / 1e6 : 0.0,
                generic_small_1m ? generic_small_1m->updates_per_s / 1e6 : 0.0, all.median_ms);
    return 0;
}

}  // namespace

void register_bench_sim(CLI::App& bench) {
    auto opt = std::make_shared<BenchSimOptions>();
    CLI::App* sim = bench.add_subcommand(
        "sim", "Simulation step per class at steady state, and the editor's nine-system frame");
    sim->add_flag("--json", opt->json, "Print one JSON object instead of a table");
    sim->add_option("--threads", opt->threads, "Threads for the multi-threaded runs (0 = all)")
        ->capture_default_str();
    sim->add_option("--seconds", opt->seconds, "Measuring time per figure")
        ->check(CLI::Range(0.01, 60.0))
        ->capture_default_str();
    sim->add_flag("--avx2", opt->avx2, "Cap the SIMD target at AVX2, to compare with AVX-512 on one machine");
    sim->add_option("--genomes", opt->genomes, "Folder with small/medium.json")
        ->capture_default_str();
    sim->callback([opt] {
        try {
            run_bench_sim(*opt);
        } catch (const io::GenomeJsonError& e) {
            std::fprintf(stderr, "neatfx bench sim: %s\n", e.what());
            throw CLI::RuntimeError(1);
        }
    });
}

}  // namespace neatfx::cli
