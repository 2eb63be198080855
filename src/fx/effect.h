// An effect: what an effect file holds and what evolution works on: its class, its settings and
// its genome. A running instance of an effect is a System (fx/system.h).
//
// Output activation. fx bounds every network output itself (velocity = max_speed * tanh(o),
// colour = (tanh(o) + 1) / 2, fx/system.h), so random effects use the Identity output
// activation: the output node passes its weighted sum (clamped to +-64 by net/) and tanh is the
// one bipolar squashing, not two in a row. Genomes with another output activation still work
// (the bench genomes use tanh): f is then applied to that activation's value.
#pragma once

#include <optional>
#include <string>

#include "fx/layout.h"
#include "fx/settings.h"
#include "neat/genome.h"
#include "neat/random.h"

namespace neatfx::fx {

struct Effect {
    EffectClass cls = EffectClass::Generic;
    EffectSettings settings;
    neat::Genome genome;  ///< inputs/outputs as network_layout(cls, settings)

    friend bool operator==(const Effect&, const Effect&) = default;
};

/// Minimal genome weights of random effects are uniform in +-this (NEAT's usual start).
inline constexpr double kRandomEffectWeightRange = 1.0;

/// A new effect of class `cls`: default_settings(cls) and a minimal genome of the class layout
/// (weights uniform in +-1, output activation Identity) whose hidden-node activation is `hidden`,
/// or, when nullopt, drawn from the paper's Table I set (neat::kPaperActivations).
Effect random_effect(EffectClass cls, Rng& rng,
                     std::optional<neat::Activation> hidden = std::nullopt);

/// The layout the effect's genome must have: network_layout(cls, settings).
NetworkLayout effect_layout(const Effect& effect);

/// Empty if the effect can run (settings valid, genome structurally valid and fitting the
/// layout), else what is wrong, naming the field ("settings.ttl_min: ...", "genome: ...").
std::string check_effect(const Effect& effect);

}  // namespace neatfx::fx
