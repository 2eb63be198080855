// `neatfx bench evolve-to [--seeds N] [--evaluations N] [--seconds S] [--json]`: the search
// toward each frozen target of bench/targets/ (search/target_search.h), per target the share of
// the way closed to its noise floor, seconds and evaluations, for an evaluation and a time budget.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/search_cli_util.h"
#include "evo/descriptor.h"
#include "io/effect_file.h"
#include "search/target_search.h"

#ifndef NEATFX_SOURCE_DIR
#define NEATFX_SOURCE_DIR "."
#endif

namespace neatfx::cli {

namespace {

struct BenchEvolveToOptions {
    int seeds = 3;
    uint64_t seed = 1;
    size_t evaluations = 3000;
    double seconds = 10.0;
    size_t threads = 0;
    bool json = false;
    search::SearchOptions tuning;  ///< population, strength spread, refinement share
    std::string targets = std::string(NEATFX_SOURCE_DIR) + "/bench/targets";
};

/// The best candidate judged at other simulation seeds than the search saw (3, 4, 5): its mean
/// distance to the target, so a fit to one seed's noise does not count as closing.
double other_seed_distance(const fx::CheckedEffect& best, const evo::Descriptor& target) {
    double sum = 0.0;
    for (uint64_t seed = 3; seed <= 5; ++seed) {
        evo::DescriptorOptions d;
        d.seed = seed;
        sum += evo::descriptor_distance(evo::describe(best, d), target);
    }
    return sum / 3.0;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Runs {
    std::vector<double> closed, closed_other, seconds, evaluations;
};

nlohmann::ordered_json summary(const Runs& r) {
    const auto mean = [](const std::vector<double>& v) {
        double s = 0.0;
        for (double x : v) s += x;
        return v.empty() ? 0.0 : s / static_cast<double>(v.size());
    };
    return {{"closed", r.closed},
            {"closed_median", median(r.closed)},
            {"closed_min", r.closed.empty() ? 0.0 : *std::min_element(r.closed.begin(), r.closed.end())},
            {"closed_other_seeds_median", median(r.closed_other)},
            {"seconds_mean", mean(r.seconds)},
            {"evaluations_mean", mean(r.evaluations)}};
}

int run_bench_evolve_to(const BenchEvolveToOptions& o) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(o.targets, ec))
        if (e.path().extension() == ".neatfx") files.push_back(e.path());
    if (ec || files.empty()) {
        std::fprintf(stderr, "neatfx bench evolve-to: %s: no .neatfx targets (%s)\n", o.targets.c_str(),
                     ec ? ec.message().c_str() : "empty folder");
        return 1;
    }
    std::sort(files.begin(), files.end());
    net::ThreadPool pool(o.threads);
    const char* modes[] = {"evaluation_budget", "time_budget"};
    nlohmann::ordered_json per_target = nlohmann::ordered_json::array();
    std::vector<double> medians[2];
    double worst_run[2] = {1e9, 1e9};
    for (const auto& file : files) {
        evo::EffectAsset target;
        try {
            target = io::load_effect(file);
        } catch (const io::EffectFileError& e) {
            std::fprintf(stderr, "neatfx bench evolve-to: %s\n", e.what());
            return 1;
        }
        const evo::Descriptor want = evo::describe(target.effect);
        nlohmann::ordered_json t = {{"name", file.stem().string()},
                                    {"class", std::string(fx::class_name(target.effect->cls))}};
        for (int m = 0; m < 2; ++m) {
            Runs runs;
            double floor = 0.0;
            for (int k = 0; k < o.seeds; ++k) {
                search::SearchOptions so = o.tuning;
                so.seed = o.seed + static_cast<uint64_t>(k);
                so.evaluations = m == 0 ? o.evaluations : 0;
                so.seconds = m == 0 ? 0.0 : o.seconds;
                search::SearchResult r;
                try {
                    r = search::search_toward(target, so, &pool);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "neatfx bench evolve-to: %s\n", e.what());
                    return 1;
                }
                floor = r.floor;
                runs.closed.push_back(search::closed_share(r.start, r.best, r.floor));
                const double other = r.candidates.empty() ? r.start : other_seed_distance(r.candidates[0].asset.effect, want);
                runs.closed_other.push_back(search::closed_share(r.start, other, r.floor));
                runs.seconds.push_back(r.seconds);
                runs.evaluations.push_back(static_cast<double>(r.evaluations));
                worst_run[m] = std::min(worst_run[m], runs.closed.back());
                if (!o.json)
                    std::fprintf(stderr, "%-10s %-17s seed %llu: closed %.2f (other seeds %.2f), %.1f s, %zu evaluations\n",
                                 file.stem().string().c_str(), modes[m], static_cast<unsigned long long>(so.seed),
                                 runs.closed.back(), runs.closed_other.back(), r.seconds, r.evaluations);
            }
            t["floor"] = floor;
            t[modes[m]] = summary(runs);
            medians[m].push_back(median(runs.closed));
        }
        per_target.push_back(t);
    }
    nlohmann::ordered_json out = {{"evaluations", o.evaluations}, {"seconds", o.seconds}, {"seeds", o.seeds},
                                  {"first_seed", o.seed}, {"threads", pool.size()}, {"targets", per_target}};
    for (int m = 0; m < 2; ++m)
        out["overall"][modes[m]] = {{"median_of_target_medians", median(medians[m])},
                                    {"worst_target_median", *std::min_element(medians[m].begin(), medians[m].end())},
                                    {"worst_run", worst_run[m]}};
    if (o.json) {
        std::printf("%s\n", out.dump(2).c_str());
        return 0;
    }
    std::printf("closed share (median over %d seeds): %zu evaluations | %.0f s\n", o.seeds, o.evaluations, o.seconds);
    for (size_t i = 0; i < per_target.size(); ++i)
        std::printf("%-10s %-8s %6.2f | %6.2f\n", per_target[i]["name"].get<std::string>().c_str(),
                    per_target[i]["class"].get<std::string>().c_str(), medians[0][i], medians[1][i]);
    for (int m = 0; m < 2; ++m)
        std::printf("%s: median %.2f, worst target %.2f, worst run %.2f\n", modes[m], median(medians[m]),
                    *std::min_element(medians[m].begin(), medians[m].end()), worst_run[m]);
    return 0;
}

}  // namespace

void register_bench_evolve_to(CLI::App& bench) {
    auto o = std::make_shared<BenchEvolveToOptions>();
    CLI::App* cmd = bench.add_subcommand("evolve-to", "The search toward each frozen target: closed share, seconds, evaluations");
    cmd->add_option("--seeds", o->seeds, "Runs per target and budget")->check(CLI::Range(1, 1000));
    cmd->add_option("--seed", o->seed, "Seed of the first run");
    cmd->add_option("--evaluations", o->evaluations, "The evaluation budget")->check(CLI::Range(size_t{9}, search::kMaxEvaluations));
    cmd->add_option("--seconds", o->seconds, "The time budget")->check(CLI::Range(0.1, search::kMaxSeconds));
    cmd->add_option("--threads", o->threads, "Threads, the caller included (default: one per core)")->check(CLI::Range(0, 256));
    cmd->add_option("--targets", o->targets, "Folder of the target files")->capture_default_str();
    add_search_tuning(*cmd, o->tuning);
    cmd->add_flag("--json", o->json, "Print JSON");
    cmd->callback([o] { throw CLI::RuntimeError(run_bench_evolve_to(*o)); });
}

}  // namespace neatfx::cli
