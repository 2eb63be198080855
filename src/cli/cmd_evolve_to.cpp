// `neatfx evolve-to`: the nine evolved automatically toward a target effect (Session::evolve_toward),
// from a reset of its class or from an effect file; the last nine are written to a folder.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "evo/variation.h"
#include "iec/session.h"

namespace neatfx::cli {

namespace {

struct EvolveToOptions {
    std::string target, from, dir;
    std::optional<uint64_t> seed;
    int generations = 10;
    double strength = 1.0;
};

int run_evolve_to(const EvolveToOptions& o) {
    const uint64_t seed = seed_or_fresh(o.seed);
    try {
        const evo::EffectAsset target = io::load_effect(o.target);
        net::ThreadPool pool;
        iec::Session s(seed, target.effect->cls, &pool);
        iec::EvolutionSettings e = s.evolution();
        e.strength = o.strength;
        if (std::string err = s.set_evolution(e); !err.empty()) throw evo::BreedError(err);
        if (!o.from.empty())
            if (std::string err = s.load_effect_as_seed(io::load_effect(o.from)); !err.empty())
                throw io::EffectFileError(o.from + ": " + err);
        const std::string name = target.metadata.name.empty() ? std::filesystem::path(o.target).stem().string()
                                                              : target.metadata.name;
        std::vector<double> closest;
        if (std::string err = s.evolve_toward(target.effect, o.generations, name, &closest); !err.empty())
            throw evo::BreedError(err);
        std::printf("target %s: noise floor %.3f (its distance to itself with another seed)\n", name.c_str(),
                    evo::noise_floor(target.effect));
        for (size_t g = 0; g < closest.size(); ++g)
            std::printf("  generation %2zu: closest %.3f\n", g, closest[g]);
        std::filesystem::create_directories(o.dir);
        for (int k = 0; k < iec::kCandidates; ++k) {
            const auto out = std::filesystem::path(o.dir) / ("candidate_" + std::to_string(k + 1) + ".neatfx");
            if (int rc = save_and_report(out.string(), s.candidate(k), seed); rc != 0) return rc;
        }
        std::printf("closest: candidate_%d.neatfx\n", s.selection().empty() ? 1 : s.selection().front() + 1);
        return 0;
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx evolve-to: %s\n", e.what());
    } catch (const evo::BreedError& e) {
        std::fprintf(stderr, "neatfx evolve-to: %s\n", e.what());
    } catch (const std::filesystem::filesystem_error& e) {
        std::fprintf(stderr, "neatfx evolve-to: cannot create %s: %s\n", o.dir.c_str(), e.code().message().c_str());
    }
    return 1;
}

}  // namespace

void register_evolve_to(CLI::App& app) {
    auto o = std::make_shared<EvolveToOptions>();
    auto* cmd = app.add_subcommand("evolve-to", "Evolve nine candidates automatically toward a target effect");
    cmd->add_option("target", o->target, "The effect to evolve toward (.neatfx)")->required();
    cmd->add_option("--from", o->from, "Start from this effect (default: a reset of the target's class)");
    cmd->add_option("--generations", o->generations, "Generations to run")->check(CLI::Range(1, iec::kMaxEvolveGenerations));
    cmd->add_option("--seed", o->seed, "Seed (default: a fresh one, printed)");
    cmd->add_option("--strength", o->strength, "Size of each step: 1 = the editor's default, 0.5 small, 2 large")
        ->check(CLI::Range(0.0, 100.0));
    cmd->add_option("-o,--output", o->dir, "Output folder (candidate_1.neatfx ... candidate_9.neatfx)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_evolve_to(*o)); });
}

}  // namespace neatfx::cli
