// `neatfx cross`: the NEAT crossover of two effect files of one class (evo::cross).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "evo/breed.h"

namespace neatfx::cli {

namespace {

struct CrossOptions {
    std::string a, b, out;
    std::optional<uint64_t> seed;
};

int run_cross(const CrossOptions& o) {
    const uint64_t seed = seed_or_fresh(o.seed);
    try {
        const evo::EffectAsset child = evo::cross(io::load_effect(o.a), io::load_effect(o.b), seed);
        return save_and_report(o.out, child, seed);
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx cross: %s\n", e.what());
        return 1;
    } catch (const evo::BreedError& e) {
        std::fprintf(stderr, "neatfx cross: %s\n", e.what());
        return 1;
    }
}

}  // namespace

void register_cross(CLI::App& app) {
    auto o = std::make_shared<CrossOptions>();
    auto* cmd = app.add_subcommand("cross", "Write the crossover of two effect files of one class");
    cmd->add_option("a", o->a, "First parent (its settings and metadata are kept)")->required();
    cmd->add_option("b", o->b, "Second parent")->required();
    cmd->add_option("--seed", o->seed, "Seed (default: a fresh one, printed)");
    cmd->add_option("-o,--output", o->out, "Output file (.neatfx)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_cross(*o)); });
}

}  // namespace neatfx::cli
