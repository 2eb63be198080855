// `neatfx mutate`: a mutated child of an effect file (io::mutate_effect, what the editor uses).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "io/effect_ops.h"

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
        const io::EffectFile child = io::mutate_effect(io::load_effect(o.in), seed, o.strength);
        return save_and_report(o.out, child, seed);
    } catch (const io::EffectFileError& e) {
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
                    "Scales weight perturbation and structural mutation rates (1 = default)")
        ->check(CLI::Range(0.0, 100.0));
    cmd->add_option("-o,--output", o->out, "Output file (.neatfx)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_mutate(*o)); });
}

}  // namespace neatfx::cli
