// `neatfx random`: a fresh random effect of a class: the editor's reset of one (evo::editor_reset,
// as nfx_effect_random), optionally in another motion frame or with extra inputs, its network
// fitted to those ports.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "evo/genes.h"
#include "evo/reset.h"
#include "evo/variation.h"
#include "fx/settings_schema.h"
#include "neat/activation.h"

namespace neatfx::cli {

namespace {

struct RandomOptions {
    std::string cls;
    std::optional<uint64_t> seed;
    std::string activation;
    std::string frame;
    std::vector<std::string> inputs;
    std::string out;
};

/// `effect` in motion frame `frame` ("" keeps it) with the extra `inputs` (age, random, time)
/// on, its genome fitted to the new ports (new connections drawn from `rng`).
fx::CheckedEffect with_ports(const fx::CheckedEffect& effect, const std::string& frame,
                             const std::vector<std::string>& inputs, Rng& rng) {
    fx::Effect e = effect.edit();
    const auto names = fx::velocity_frame_names();
    if (!frame.empty())
        e.settings.velocity_frame =
            static_cast<fx::VelocityFrame>(std::find(names.begin(), names.end(), frame) - names.begin());
    for (const std::string& in : inputs) {
        if (in == "age") e.settings.input_age = true;
        if (in == "random") e.settings.input_random = true;
        if (in == "time") e.settings.input_time = true;
    }
    e.genome = evo::fit_to_layout(e.genome, fx::effect_layout(e), evo::kResetWeightRange, rng);
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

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
    evo::EffectAsset f = evo::editor_reset(*cls, fx::default_settings(*cls), breed, 1, seed)[0];
    Rng rng(seed ^ 0x5bd1e995u);  // the new ports' connections
    if (!o.frame.empty() || !o.inputs.empty()) f.effect = with_ports(f.effect, o.frame, o.inputs, rng);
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
    const auto frames = fx::velocity_frame_names();
    cmd->add_option("--frame", o->frame, "Motion frame of the velocity outputs (default cartesian)")
        ->check(CLI::IsMember(std::vector<std::string>(frames.begin(), frames.end())));
    cmd->add_option("--input", o->inputs, "An extra network input, repeatable")
        ->check(CLI::IsMember({"age", "random", "time"}));
    cmd->add_option("-o,--output", o->out, "Output file (.neatfx)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_random(*o)); });
}

}  // namespace neatfx::cli
