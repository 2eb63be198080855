// `neatfx bench variety [--resets N] [--json]`: how different the nine of a reset are, per class
// (research/variety.h): straight jets, motion kinds, blobs, behaviour distance, colour over
// life, popping. A benchmark of evolvability's starting point, never a timed test.
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "research/variety.h"

namespace neatfx::cli {

namespace {

struct VarietyCliOptions {
    bool json = false, plain = false;
    int resets = 100;
    uint64_t seed = 1;
};

int run_bench_variety(const VarietyCliOptions& o) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    out["resets"] = o.resets;
    out["seed"] = o.seed;
    auto& classes = out["classes"] = nlohmann::ordered_json::object();
    if (!o.json)
        std::printf("%-8s %8s %7s %6s %9s %9s %9s %8s  kinds (share)\n", "class", "straight", "kinds",
                    "blobs", "distance", "colour", "popping", "ms/desc");
    net::ThreadPool pool;
    out["reset"] = o.plain ? "plain (evo::reset_candidates)" : "the editor's (evo::diverse_reset)";
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto cls = static_cast<fx::EffectClass>(c);
        const research::VarietyFigures f = research::measure_variety(cls, {o.resets, o.seed, o.plain, &pool});
        nlohmann::ordered_json kinds = nlohmann::ordered_json::object();
        std::string kinds_text;
        for (int k = 0; k < evo::kMotionKindCount; ++k) {
            const std::string name(evo::motion_kind_name(static_cast<evo::MotionKind>(k)));
            kinds[name] = f.kind_share[static_cast<size_t>(k)];
            char buf[48];
            std::snprintf(buf, sizeof buf, " %s %.2f", name.c_str(), f.kind_share[static_cast<size_t>(k)]);
            kinds_text += buf;
        }
        classes[std::string(fx::class_name(cls))] = {
            {"candidates", f.candidates},          {"straight_jet_share", f.straight_jets},
            {"motion_kinds_per_nine", f.kinds_per_reset}, {"blob_share", f.blobs},
            {"kind_share", kinds},                 {"mean_pairwise_distance", f.pairwise_distance},
            {"colour_over_life_share", f.colour_over_life}, {"popping_share", f.popping},
            {"describe_ms", f.describe_ms}};
        if (!o.json)
            std::printf("%-8s %8.2f %7.2f %6.2f %9.3f %9.2f %9.2f %8.3f %s\n",
                        std::string(fx::class_name(cls)).c_str(), f.straight_jets, f.kinds_per_reset,
                        f.blobs, f.pairwise_distance, f.colour_over_life, f.popping, f.describe_ms,
                        kinds_text.c_str());
    }
    if (o.json) std::printf("%s\n", out.dump(2).c_str());
    return 0;
}

}  // namespace

void register_bench_variety(CLI::App& bench) {
    auto o = std::make_shared<VarietyCliOptions>();
    CLI::App* cmd = bench.add_subcommand("variety", "How different the nine of a reset are, per class");
    cmd->add_option("--resets", o->resets, "Resets per class (nine candidates each)")->check(CLI::Range(1, 100000));
    cmd->add_option("--seed", o->seed, "Seed of the first reset");
    cmd->add_flag("--plain", o->plain, "Nine random candidates as drawn, without the reset's pool");
    cmd->add_flag("--json", o->json, "Print JSON");
    cmd->callback([o] { throw CLI::RuntimeError(run_bench_variety(*o)); });
}

}  // namespace neatfx::cli
