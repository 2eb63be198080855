// `neatfx offspring`: the editor's offspring of one or more effect files (evo::editor_offspring),
// steered as the editor's buttons steer them (evo/step.h).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "evo/step.h"
#include "evo/variation.h"

namespace neatfx::cli {

namespace {

struct OffspringOptions {
    std::vector<std::string> parents;
    std::string dir;
    std::optional<uint64_t> seed;
    int count = 8;
    double strength = 1.0;
    std::string steer = "as-set";
};

std::vector<std::string> steer_names() {
    std::vector<std::string> out;
    for (int i = 0; i < evo::kSteerCount; ++i) out.emplace_back(evo::steer_name(static_cast<evo::Steer>(i)));
    return out;
}

int run_offspring(const OffspringOptions& o) {
    const uint64_t seed = seed_or_fresh(o.seed);
    try {
        std::vector<evo::EffectAsset> parents;
        for (const auto& p : o.parents) parents.push_back(io::load_effect(p));
        evo::BreedSettings settings;  // the editor's defaults
        settings.strength = o.strength;
        settings = evo::with_step(settings, evo::step_of(settings).steered(*evo::steer_from_name(o.steer)));
        net::ThreadPool pool;
        const std::vector<evo::EffectAsset> kids =
            evo::editor_offspring(parents, static_cast<size_t>(o.count), settings, seed, &pool);
        std::filesystem::create_directories(o.dir);
        for (size_t k = 0; k < kids.size(); ++k) {
            const std::string out = (std::filesystem::path(o.dir) / ("offspring_" + std::to_string(k + 1) + ".neatfx")).string();
            if (int rc = save_and_report(out, kids[k], seed); rc != 0) return rc;
        }
        return 0;
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx offspring: %s\n", e.what());
    } catch (const evo::BreedError& e) {
        std::fprintf(stderr, "neatfx offspring: %s\n", e.what());
    } catch (const std::filesystem::filesystem_error& e) {
        std::fprintf(stderr, "neatfx offspring: cannot create %s: %s\n", o.dir.c_str(), e.code().message().c_str());
    }
    return 1;
}

}  // namespace

void register_offspring(CLI::App& app) {
    auto o = std::make_shared<OffspringOptions>();
    auto* cmd = app.add_subcommand("offspring", "Write the editor's offspring of one or more effect files");
    cmd->add_option("files", o->parents, "Parent effect files (two or more: crossovers and mutants of each)")
        ->required();
    cmd->add_option("--count", o->count, "Offspring to write")->check(CLI::Range(1, 64));
    cmd->add_option("--seed", o->seed, "Seed (default: a fresh one, printed)");
    cmd->add_option("--strength", o->strength,
                    "Size of the change: 1 = the editor's default step, 0.5 small, 2 large, 0 clones")
        ->check(CLI::Range(0.0, 100.0));
    cmd->add_option("--steer", o->steer,
                    "How the step is varied, as the editor's buttons: as-set, fine-tune (weights only, half the "
                    "step), more-like-this (a third), surprise-me (four times)")
        ->check(CLI::IsMember(steer_names()));
    cmd->add_option("-o,--output", o->dir, "Output folder (offspring_1.neatfx ...)")->required();
    cmd->callback([o] { throw CLI::RuntimeError(run_offspring(*o)); });
}

}  // namespace neatfx::cli
