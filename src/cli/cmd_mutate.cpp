// `neatfx mutate`: a mutated child of an effect file (evo::mutate at the editor's default rates).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "evo/breed.h"

namespace neatfx::cli {

namespace {

struct MutateOptions {
    std::string in, out;
    std::optional<uint64_t> seed;
    double strength = 1.0;
};

int run_mutate(const MutateOptions& o) {
    const uint64_t seed = seed_or_fresh(o.seed);
    try {
        evo::BreedSettings settings;  // the editor's defaults
        settings.strength = o.strength;
        const evo::EffectAsset child = evo::mutate(io::load_effect(o.in), settings, seed);
        return save_and_report(o.out, child, seed);
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx mutate: %s\n", e.what());
        return 1;
    } catch (const evo::BreedError& e) {
        std::fprintf(stderr, "neatfx mutate: %s\n", e.what());
        return 1;
    }
}

}  // namespace

void register_mutate(CLI::App& app) {
    auto o = std::make_shared<MutateOptions>();
    auto* cmd = app.add_subcommand("mutate", "Write a mutated child of an effect file");
    cmd->add_option("file", o->in, "Parent effect file")->required();
    cmd->add_option("--seed", o->seed, "Seed (default: a fresh one, printed)");
    cmd->add_option("--strength", o->strength,
                    "Scales every part of the mutation: 1 = the editor's default step, 0.1 a small one")
        ->check(CLI::Range(0.0, 100.0));
    cmd->add_option("-o,--output", o->out, "Output file (.neatfx)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_mutate(*o)); });
}

}  // namespace neatfx::cli
