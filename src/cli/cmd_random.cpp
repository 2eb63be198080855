// `neatfx random`: a fresh random effect of a class: the editor's reset of one (evo::editor_reset),
// as nfx_effect_random.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "evo/variation.h"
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
    evo::BreedSettings breed;  // the editor's defaults; --activation: the only one drawn
    if (act) breed.mutation.allowed_activations = {*act};
    const evo::EffectAsset f = evo::editor_reset(*cls, fx::default_settings(*cls), breed, 1, seed)[0];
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
                    "Activation (default: drawn from the paper's set), e.g. tanh, sine");
    cmd->add_option("-o,--output", o->out, "Output file (.neatfx)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_random(*o)); });
}

}  // namespace neatfx::cli
