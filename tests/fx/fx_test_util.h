// Helpers for the fx/ tests: hand-wired genomes for a class layout, evolved random genomes, and
// finiteness checks over a system's state.
#pragma once

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <tuple>
#include <string>
#include <utility>
#include <vector>

#include "fx/effect.h"
#include "fx/system.h"
#include "neat/genome.h"
#include "neat/markings.h"
#include "neat/mutation.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::fx::testing {

/// A genome of `layout` (its input, bias and output nodes); connections (input name or "bias",
/// output name, weight); Identity outputs, so output = weighted sum.
inline neat::Genome wired_genome(const NetworkLayout& layout,
                                 std::initializer_list<std::tuple<std::string, std::string, double>> wires,
                                 neat::Activation output = neat::Activation::Identity) {
    Rng unused(0);
    neat::Genome g = neat::minimal_genome(layout.minimal(), neat::Activation::Tanh, output, 0.0, unused);
    g.connections.clear();
    const std::vector<std::string> inputs = layout.input_names(), outputs = layout.output_names();
    auto in_id = [&](const std::string& name) -> neat::NodeId {
        if (name == "bias") return neat::io_node_id(neat::NodeKind::Bias, "bias");
        for (const auto& n : inputs)
            if (n == name) return neat::io_node_id(neat::NodeKind::Input, n);
        throw std::invalid_argument("no input " + name);
    };
    auto out_id = [&](const std::string& name) -> neat::NodeId {
        for (const auto& n : outputs)
            if (n == name) return neat::io_node_id(neat::NodeKind::Output, n);
        throw std::invalid_argument("no output " + name);
    };
    for (const auto& [in, out, w] : wires) {
        const neat::NodeId a = in_id(in), b = out_id(out);
        g.add_connection({neat::connection_innovation(a, b), a, b, w, true});
    }
    return g;
}

/// An effect of `cls` with the given settings and a genome built by `wired_genome`.
inline CheckedEffect wired_effect(EffectClass cls, const EffectSettings& s,
                                  std::initializer_list<std::tuple<std::string, std::string, double>> wires) {
    Effect e;
    e.cls = cls;
    e.settings = s;
    e.genome = wired_genome(network_layout(cls, s), wires);
    return CheckedEffect::check_or_throw(std::move(e));
}

/// A random effect of `cls` mutated `generations` times (hidden nodes, new connections,
/// recurrent ones too), with hidden activation `act`.
inline CheckedEffect evolved_effect(EffectClass cls, neat::Activation act, uint64_t seed, int generations = 30) {
    Rng rng(seed);
    Effect e = neatfx::fixtures::minimal_effect(cls, rng, act).edit();
    neat::MutationSettings ms;
    ms.add_node_prob = 0.5;
    ms.add_connection_prob = 0.6;
    ms.feed_forward = false;  // recurrent connections too: network state slots
    for (int g = 0; g < generations; ++g) neat::mutate(e.genome, ms, rng);
    e.genome.hidden_activation = act;
    return CheckedEffect::check_or_throw(std::move(e));
}

/// A hand-built effect checked, for a System (throws with the reason if it cannot run).
inline CheckedEffect checked(Effect e) { return CheckedEffect::check_or_throw(std::move(e)); }

/// `e` with settings `s` (the layout options must stay), checked again.
inline CheckedEffect with_settings(const CheckedEffect& e, const EffectSettings& s) {
    Effect draft = e.edit();
    draft.settings = s;
    return CheckedEffect::check_or_throw(std::move(draft));
}

/// True if every float of the live state is finite.
inline bool all_finite(const System& s) {
    const ElementView v = s.elements();
    for (auto span : {v.px, v.py, v.pz, v.vx, v.vy, v.vz, v.r, v.g, v.b, v.size, v.alpha})
        for (float x : span)
            if (!std::isfinite(x)) return false;
    for (size_t p = 0; p < s.count() && s.effect_class() == EffectClass::Trail; ++p)
        for (size_t k = 0; k < s.trail_count(p); ++k) {
            const TrailPoint t = s.trail_point(p, k);
            if (!std::isfinite(t.position.x + t.position.y + t.position.z + t.r + t.g + t.b))
                return false;
        }
    return true;
}

inline constexpr EffectClass kAllClasses[] = {EffectClass::Generic, EffectClass::Beam,
                                              EffectClass::Plane, EffectClass::Trail};

}  // namespace neatfx::fx::testing
