// Helpers for the fx/ tests: hand-wired genomes for a class layout, evolved random genomes, and
// finiteness checks over a system's state.
#pragma once

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <tuple>
#include <string>
#include <utility>

#include "fx/effect.h"
#include "fx/system.h"
#include "neat/genome.h"
#include "neat/innovation.h"
#include "neat/mutation.h"

namespace neatfx::fx::testing {

/// A genome of `layout`: inputs ids 0.., the bias next, then the outputs; connections
/// (input name or "bias", output name, weight); Identity outputs, so output = weighted sum.
inline neat::Genome wired_genome(const NetworkLayout& layout,
                                 std::initializer_list<std::tuple<std::string, std::string, double>> wires,
                                 neat::Activation output = neat::Activation::Identity) {
    neat::Genome g;
    g.hidden_activation = neat::Activation::Tanh;
    g.output_activation = output;
    const auto ni = static_cast<neat::NodeId>(layout.inputs.size());
    for (neat::NodeId i = 0; i < ni; ++i) g.add_node({i, neat::NodeKind::Input, neat::Activation::Identity});
    g.add_node({ni, neat::NodeKind::Bias, neat::Activation::Identity});
    for (size_t o = 0; o < layout.outputs.size(); ++o)
        g.add_node({ni + 1 + static_cast<neat::NodeId>(o), neat::NodeKind::Output, output});
    auto in_id = [&](const std::string& name) -> neat::NodeId {
        if (name == "bias") return ni;
        for (size_t i = 0; i < layout.inputs.size(); ++i)
            if (layout.inputs[i] == name) return static_cast<neat::NodeId>(i);
        throw std::invalid_argument("no input " + name);
    };
    auto out_id = [&](const std::string& name) -> neat::NodeId {
        for (size_t o = 0; o < layout.outputs.size(); ++o)
            if (layout.outputs[o] == name) return ni + 1 + static_cast<neat::NodeId>(o);
        throw std::invalid_argument("no output " + name);
    };
    neat::Innovation innov = 0;
    for (const auto& [in, out, w] : wires) g.add_connection({innov++, in_id(in), out_id(out), w, true});
    return g;
}

/// An effect of `cls` with the given settings and a genome built by `wired_genome`.
inline Effect wired_effect(EffectClass cls, const EffectSettings& s,
                           std::initializer_list<std::tuple<std::string, std::string, double>> wires) {
    Effect e;
    e.cls = cls;
    e.settings = s;
    e.genome = wired_genome(network_layout(cls, s), wires);
    return e;
}

/// A random effect of `cls` mutated `generations` times (hidden nodes, new connections,
/// recurrent ones too), with hidden activation `act`.
inline Effect evolved_effect(EffectClass cls, neat::Activation act, uint64_t seed, int generations = 30) {
    Rng rng(seed);
    Effect e = random_effect(cls, rng, act);
    neat::InnovationHistory history = neat::InnovationHistory::for_layout(effect_layout(e).minimal());
    neat::MutationSettings ms;
    ms.add_node_prob = 0.5;
    ms.add_connection_prob = 0.6;
    ms.feed_forward = false;  // recurrent connections too: network state slots
    for (int g = 0; g < generations; ++g) neat::mutate(e.genome, ms, history, rng);
    e.genome.hidden_activation = act;
    return e;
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
