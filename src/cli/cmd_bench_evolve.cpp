// `neatfx bench evolve [--seeds N] [--generations G] [--json]`: the evolvability benchmark
// (research/evolve.h) over the frozen targets in bench/targets/, judged by the benchmark's own
// descriptor and by 64x64 renders at two times; each strategy also as a share of the oracle's
// ceiling. `--write-targets DIR` writes the targets' files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "io/effect_file.h"
#include "io/readable_text.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "research/evolve.h"

#ifndef NEATFX_SOURCE_DIR
#define NEATFX_SOURCE_DIR "."
#endif

namespace neatfx::cli {

namespace {

struct EvolveCliOptions {
    bool json = false, no_render = false;
    int seeds = 8, generations = 20;
    uint64_t seed = 1;
    double strength = 1.0;
    std::string targets = std::string(NEATFX_SOURCE_DIR) + "/bench/targets";
    std::string write_targets;
    std::vector<std::string> strategies;  ///< names; empty: all
};

/// The render judge: 64x64 frames at 1.0 and 2.5 s seen from one fixed camera (not auto-framed:
/// size and place count), averaged down to 16x16 so a particle a few pixels off still overlaps;
/// the distance is the relative L1 sum|a - b| / (sum a + sum b) over rgb, 0 (equal) .. 1 (disjoint).
struct RenderJudge {
    render::HeadlessContext context;
    render::Renderer renderer;
    std::vector<render::Image> target;

    std::vector<render::Image> frames(const fx::CheckedEffect& e, uint64_t seed) {
        render::FrameOptions fo;
        fo.width = fo.height = 64;
        fo.samples = 0;
        fo.seed = seed;
        fo.camera = render::CameraPose{30.0f, 20.0f, 10.0f};
        fo.background = glm::vec4(0, 0, 0, 1);
        auto view = render::OffscreenEffect::create(e, fo, renderer);
        if (!view) return {};
        return {view->frame_at(1.0), view->frame_at(2.5)};
    }
    static std::vector<double> blocks(const render::Image& im) {
        constexpr int kBlock = 4, kSide = 16;
        std::vector<double> out(kSide * kSide * 3, 0.0);
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x)
                for (int c = 0; c < 3; ++c)
                    out[((y / kBlock) * kSide + x / kBlock) * 3 + c] += im.pixel(x, y)[c];
        return out;
    }
    double distance(const fx::CheckedEffect& e, uint64_t seed) {
        const std::vector<render::Image> f = frames(e, seed);
        if (f.size() != target.size() || f.empty()) return 1.0;
        double d = 0;
        for (size_t k = 0; k < f.size(); ++k) {
            const std::vector<double> a = blocks(f[k]), b = blocks(target[k]);
            double diff = 0, sum = 1e-9;
            for (size_t i = 0; i < a.size(); ++i) diff += std::fabs(a[i] - b[i]), sum += a[i] + b[i];
            d += diff / sum;
        }
        return d / static_cast<double>(f.size());
    }
};

nlohmann::ordered_json per_strategy(const std::array<std::vector<double>, research::kStrategyCount>& v,
                                    const std::vector<std::string>& judges, const std::array<bool, research::kStrategyCount>& ran) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (int s = 0; s < research::kStrategyCount; ++s) {
        if (!ran[static_cast<size_t>(s)]) continue;
        nlohmann::ordered_json by_judge = nlohmann::ordered_json::object();
        for (size_t j = 0; j < judges.size(); ++j) by_judge[judges[j]] = v[static_cast<size_t>(s)][j];
        out[std::string(research::strategy_name(static_cast<research::Strategy>(s)))] = by_judge;
    }
    return out;
}

int run_bench_evolve(const EvolveCliOptions& o) {
    if (!o.write_targets.empty()) {
        std::filesystem::create_directories(o.write_targets);
        for (const auto& t : research::build_targets())
            io::save_effect(std::filesystem::path(o.write_targets) / (t.name + ".neatfx"), t.asset);
        std::printf("wrote %zu targets to %s\n", research::build_targets().size(), o.write_targets.c_str());
        return 0;
    }
    std::vector<research::Target> targets;
    for (const auto& t : research::build_targets()) {  // the names, in order; the files hold the effects
        try {
            targets.push_back({t.name, io::load_effect(std::filesystem::path(o.targets) / (t.name + ".neatfx"))});
        } catch (const io::EffectFileError& e) {
            std::fprintf(stderr, "neatfx bench evolve: %s\n", e.what());
            return 1;
        }
    }
    std::vector<research::Judge> judges = {research::descriptor_judge()};
    std::shared_ptr<RenderJudge> rj;
    if (!o.no_render) {
        std::string error;
        auto context = render::create_headless_context(&error);
        auto renderer = context ? render::Renderer::create(&error) : std::nullopt;
        if (!renderer) {
            std::fprintf(stderr, "neatfx bench evolve: no headless OpenGL (%s); use --no-render\n", error.c_str());
            return 1;
        }
        rj = std::make_shared<RenderJudge>(RenderJudge{std::move(*context), std::move(*renderer), {}});
        judges.push_back({"render",
                          [rj](const fx::CheckedEffect& e) { rj->target = rj->frames(e, 1); },
                          [rj](const fx::CheckedEffect& e, uint64_t seed) { return rj->distance(e, seed); }});
    }
    research::EvolveOptions eo;
    eo.generations = o.generations;
    eo.seeds = o.seeds;
    eo.seed = o.seed;
    eo.strength = o.strength;
    if (!o.strategies.empty()) {
        eo.strategies.fill(false);
        for (const std::string& name : o.strategies) {
            int found = -1;
            for (int s = 0; s < research::kStrategyCount; ++s)
                if (research::strategy_name(static_cast<research::Strategy>(s)) == name) found = s;
            if (found < 0) {
                std::fprintf(stderr, "neatfx bench evolve: --strategies: unknown strategy \"%s\" (offspring, mutation, "
                             "random, oracle, listening, ranking, rejecting)\n", io::readable_text(name).c_str());
                return 2;
            }
            eo.strategies[static_cast<size_t>(found)] = true;
        }
    }
    const research::EvolveFigures f = research::measure_evolvability(targets, judges, eo);

    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    out["generations"] = o.generations;
    out["seeds"] = o.seeds;
    out["judges"] = f.judges;
    nlohmann::ordered_json per_target = nlohmann::ordered_json::array();
    for (const auto& t : f.targets)
        per_target.push_back({{"name", t.name}, {"class", std::string(fx::class_name(t.cls))}, {"floor", t.floor},
                              {"closed_after_10", per_strategy(t.closed10, f.judges, f.ran)},
                              {"closed_after_20", per_strategy(t.closed20, f.judges, f.ran)},
                              {"gap_after_20", per_strategy(t.gap20, f.judges, f.ran)}});
    out["targets"] = per_target;
    const research::EvolveSummary sum = research::summarise(f);
    nlohmann::ordered_json rates = nlohmann::ordered_json::object();
    for (int s = 0; s < research::kStrategyCount; ++s)
        if (f.ran[static_cast<size_t>(s)]) rates[std::string(research::strategy_name(static_cast<research::Strategy>(s)))] = {
            {"duds", f.duds[static_cast<size_t>(s)]}, {"near_duplicates", f.near_duplicates[static_cast<size_t>(s)]}};
    nlohmann::ordered_json latency = nlohmann::ordered_json::object();
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto i = static_cast<size_t>(c);
        latency[std::string(fx::class_name(static_cast<fx::EffectClass>(c)))] = {
            {"reset", f.reset_ms[i]}, {"new_generation_fresh", f.generation_ms_fresh[i]},
            {"new_generation_after_30", f.generation_ms_30[i]},
            {"new_generation_listening_after_30", f.listening_ms_30[i]},
            {"model_trusted_after_30", f.listening_trusted[i]}};
    }
    latency["threads"] = std::thread::hardware_concurrency();
    out["overall"] = {{"closed_after_10", per_strategy(sum.closed10, f.judges, f.ran)},
                      {"closed_after_20", per_strategy(sum.closed20, f.judges, f.ran)},
                      {"closed_after_20_spread_over_seeds", per_strategy(sum.spread20, f.judges, f.ran)},
                      {"closed_after_20_share_of_oracle", per_strategy(sum.share_of_oracle, f.judges, f.ran)},
                      {"gap_after_20", per_strategy(sum.gap20, f.judges, f.ran)},
                      {"gap_over_random", per_strategy(sum.gap_over_random, f.judges, f.ran)},
                      {"candidates", rates},
                      {"latency_ms", latency}};
    if (o.json) {
        std::printf("%s\n", out.dump(2).c_str());
        return 0;
    }
    std::printf("closed after 20 generations (share of the way to the noise floor), judge %s:\n", f.judges.back().c_str());
    std::printf("%-10s %-8s", "target", "class");
    for (int s = 0; s < research::kStrategyCount; ++s)
        if (f.ran[static_cast<size_t>(s)]) std::printf(" %10s", std::string(research::strategy_name(static_cast<research::Strategy>(s))).c_str());
    std::printf("\n");
    const size_t jl = f.judges.size() - 1;
    for (const auto& t : f.targets) {
        std::printf("%-10s %-8s", t.name.c_str(), std::string(fx::class_name(t.cls)).c_str());
        for (size_t s = 0; s < research::kStrategyCount; ++s)
            if (f.ran[s]) std::printf(" %10.2f", t.closed20[s][jl]);
        std::printf("\n");
    }
    for (size_t j = 0; j < f.judges.size(); ++j) {
        std::printf("overall (%s), per strategy: closed after 10 / after 20 (spread over seeds), share of oracle, gap / random's\n",
                    f.judges[j].c_str());
        for (size_t s = 0; s < research::kStrategyCount; ++s)
            if (f.ran[s]) std::printf("  %-10s %.2f / %.2f (%.2f), %.2f, %.2f\n",
                        std::string(research::strategy_name(static_cast<research::Strategy>(s))).c_str(), sum.closed10[s][j],
                        sum.closed20[s][j], sum.spread20[s][j], sum.share_of_oracle[s][j], sum.gap_over_random[s][j]);
    }
    std::printf("duds, near-duplicates:");
    for (size_t s = 0; s < research::kStrategyCount; ++s)
        if (f.ran[s]) std::printf(" %s %.3f %.3f;", std::string(research::strategy_name(static_cast<research::Strategy>(s))).c_str(),
                    f.duds[s], f.near_duplicates[s]);
    std::printf("\n");
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto i = static_cast<size_t>(c);
        std::printf("latency %-8s reset %6.1f ms, new generation %6.1f ms fresh, %6.1f ms after 30 generations, "
                    "%6.1f ms listening after 30 (model %s)\n",
                    std::string(fx::class_name(static_cast<fx::EffectClass>(c))).c_str(), f.reset_ms[i],
                    f.generation_ms_fresh[i], f.generation_ms_30[i], f.listening_ms_30[i],
                    f.listening_trusted[i] ? "trusted" : "not trusted");
    }
    return 0;
}

}  // namespace

void register_bench_evolve(CLI::App& bench) {
    auto o = std::make_shared<EvolveCliOptions>();
    CLI::App* cmd = bench.add_subcommand("evolve", "Evolvability: a simulated designer works toward the frozen targets");
    cmd->add_option("--seeds", o->seeds, "Runs per target and strategy")->check(CLI::Range(1, 1000));
    cmd->add_option("--generations", o->generations, "Generations per run")->check(CLI::Range(1, 1000));
    cmd->add_option("--seed", o->seed, "Seed of the first run");
    cmd->add_option("--targets", o->targets, "Folder of the target files")->capture_default_str();
    cmd->add_option("--write-targets", o->write_targets, "Write the targets' files to DIR and exit");
    cmd->add_option("--strength", o->strength, "The designer's strength for the offspring (1: the editor's default)")
        ->check(CLI::Range(0.01, 100.0));
    cmd->add_option("--strategies", o->strategies, "Only these strategies (offspring mutation random oracle "
                                                   "listening ranking rejecting; default all)")
        ->delimiter(',');
    cmd->add_flag("--no-render", o->no_render, "Judge by the descriptor only (no OpenGL)");
    cmd->add_flag("--json", o->json, "Print JSON");
    cmd->callback([o] { throw CLI::RuntimeError(run_bench_evolve(*o)); });
}

}  // namespace neatfx::cli
