// Helpers for the iec tests: session scripts, genome probes, error capture.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <set>
#include <string>
#include <unistd.h>

#include "fx/effect.h"
#include "iec/session.h"
#include "neat/genome.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::iec::testing {

/// The whole file as bytes ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// A fresh folder under the system temp folder, unique per test name and process.
inline std::filesystem::path temp_dir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() /
               ("neatfx_iec_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// Ids of the hidden nodes of a genome.
inline std::set<neat::NodeId> hidden_ids(const neat::Genome& g) {
    std::set<neat::NodeId> out;
    for (const auto& n : g.nodes)
        if (n.kind == neat::NodeKind::Hidden) out.insert(n.id);
    return out;
}

/// Innovation numbers of a genome's connection genes.
inline std::set<neat::Innovation> innovations(const neat::Genome& g) {
    std::set<neat::Innovation> out;
    for (const auto& c : g.connections) out.insert(c.innovation);
    return out;
}

/// A valid random effect whose connections are all disabled but the first, so add-node can
/// only split that one.
inline evo::EffectAsset one_connection_effect(fx::EffectClass cls, uint64_t seed) {
    Rng rng(seed);
    evo::EffectAsset f;
    fx::Effect e = neatfx::fixtures::minimal_effect(cls, rng, neat::Activation::Sine).edit();
    for (size_t i = 1; i < e.genome.connections.size(); ++i) e.genome.connections[i].enabled = false;
    f.effect = fx::CheckedEffect::check_or_throw(std::move(e));
    f.lineage.id = "seed0001";
    f.metadata.name = "one connection";
    return f;
}

/// A short script of every kind of action (selection, offspring, crossover, branch, undo,
/// reset, settings), the same for any session.
inline void run_script(Session& s) {
    s.select(3);
    s.new_generation();
    s.select(0);
    s.toggle_select(5);
    s.new_generation();  // crossover
    s.undo();
    s.select(7);
    s.new_generation();  // a second child: a branch
    EvolutionSettings e = s.evolution();
    e.refine = true;
    s.set_evolution(e);
    s.select(1);
    s.new_generation();
    fx::EffectSettings st = s.settings();
    st.ttl_max = 3.0f;
    s.set_settings(st);
    s.set_class(fx::EffectClass::Beam);
    s.reset();
    s.undo();
    s.redo();
    s.select(2);
}

}  // namespace neatfx::iec::testing
