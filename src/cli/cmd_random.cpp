// `neatfx random`: a fresh random effect of a class (minimal genome, random weights, defaults).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "neat/activation.h"

namespace neatfx::cli {

namespace {

struct RandomOptions {
    std::string cls;
    std::optional<uint64_t> seed;
    std::string activation;
    std::string out;
};

int run_random(const RandomOptions& o) {
    const auto cls = fx::class_from_name(o.cls);
    std::optional<neat::Activation> act;
    if (!o.activation.empty()) {
        act = neat::activation_from_name(o.activation);
        if (!act) {
            std::fprintf(stderr, "neatfx random: unknown activation \"%s\"\n", o.activation.c_str());
            return 2;
        }
    }
    const uint64_t seed = seed_or_fresh(o.seed);
    Rng rng(seed);
    evo::EffectAsset f;
    f.effect = fx::random_effect(*cls, rng, act);
    Rng id_rng(rng.next() ^ (0x9E3779B97F4A7C15ull * (static_cast<uint64_t>(*cls) + 1)));
    f.lineage.id = evo::new_effect_id(id_rng);  // differs between classes of one seed
    return save_and_report(o.out, f, seed);
}

}  // namespace

void register_random(CLI::App& app) {
    auto o = std::make_shared<RandomOptions>();
    auto* cmd = app.add_subcommand("random", "Write a fresh random effect of a class");
    cmd->add_option("--class", o->cls, "Effect class")
        ->required()
        ->check(CLI::IsMember({"generic", "beam", "plane", "trail"}));
    cmd->add_option("--seed", o->seed, "Seed (default: a fresh one, printed)");
    cmd->add_option("--activation", o->activation,
                    "Hidden activation (default: drawn from the paper's set), e.g. tanh, sine");
    cmd->add_option("-o,--output", o->out, "Output file (.neatfx)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_random(*o)); });
}

}  // namespace neatfx::cli
