#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "research/xor.h"

namespace neatfx::cli {

namespace {

struct XorOptions {
    int runs = 100;
    uint64_t seed = 1;
    bool json = false;
    int max_generations = 500;
};

int run_xor_command(const XorOptions& o) {
    const auto settings = experiments::xor_settings();
    std::vector<experiments::XorRun> runs;
    for (int r = 0; r < o.runs; ++r) {
        // Run r uses seed + r, so any single run can be reproduced with --runs 1 --seed S.
        runs.push_back(experiments::run_xor(o.seed + static_cast<uint64_t>(r), settings, o.max_generations));
        const auto& run = runs.back();
        if (!o.json)
            std::printf("run %3d  seed %-6llu %-8s generations %3d  evaluations %6lld  hidden %d  connections %d\n",
                        r + 1, static_cast<unsigned long long>(run.seed),
                        run.solved ? "solved" : "FAILED", run.generations,
                        static_cast<long long>(run.evaluations), run.hidden_nodes, run.connections);
    }
    const auto s = experiments::summarize(runs);
    if (o.json) {
        nlohmann::json j;
        j["runs"] = s.runs;
        j["solved"] = s.solved;
        j["mean_evaluations"] = s.mean_evaluations;
        j["median_evaluations"] = s.median_evaluations;
        j["mean_generations"] = s.mean_generations;
        j["mean_hidden_nodes"] = s.mean_hidden_nodes;
        j["worst_evaluations"] = s.worst_evaluations;
        j["worst_seed"] = s.worst_seed;
        j["seed"] = o.seed;
        j["population"] = settings.population_size;
        nlohmann::json per_run = nlohmann::json::array();
        for (const auto& r : runs)
            per_run.push_back({{"seed", r.seed}, {"solved", r.solved}, {"generations", r.generations},
                               {"evaluations", r.evaluations}, {"hidden_nodes", r.hidden_nodes}});
        j["per_run"] = per_run;
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        std::printf("\nXOR, population %d: %d of %d runs solved\n", settings.population_size,
                    s.solved, s.runs);
        std::printf("evaluations: mean %.0f, median %.0f (2002 paper: mean 4755)\n",
                    s.mean_evaluations, s.median_evaluations);
        std::printf("generations: mean %.1f (paper: 32); hidden nodes of winners: mean %.2f (paper: 2.35)\n",
                    s.mean_generations, s.mean_hidden_nodes);
        std::printf("worst solved run: seed %llu, %lld evaluations\n",
                    static_cast<unsigned long long>(s.worst_seed), static_cast<long long>(s.worst_evaluations));
    }
    return s.solved == s.runs ? 0 : 1;
}

}  // namespace

void register_xor(CLI::App& app) {
    auto opts = std::make_shared<XorOptions>();
    auto* cmd = app.add_subcommand("xor", "Run the XOR experiment of the NEAT paper (Stanley 2002)");
    cmd->add_option("--runs", opts->runs, "Number of runs")->check(CLI::Range(1, 100000));
    cmd->add_option("--seed", opts->seed, "Seed of the first run; run k uses seed+k");
    cmd->add_option("--max-generations", opts->max_generations, "Give up a run after this many")
        ->check(CLI::Range(1, 100000));
    cmd->add_flag("--json", opts->json, "Print one JSON object instead of text");
    cmd->callback([opts] { throw CLI::RuntimeError(run_xor_command(*opts)); });
}

}  // namespace neatfx::cli
