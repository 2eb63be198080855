// An effect: what evolution works on and an effect file holds: its class, its settings and its
// genome. CheckedEffect is an effect that passed check_effect; it can only be made by checking,
// so code holding one never checks again (docs/architecture.md, "Checks at boundaries").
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
    EffectSettings settings = default_settings(EffectClass::Generic);
    neat::Genome genome;  ///< inputs/outputs as network_layout(cls, settings)

    friend bool operator==(const Effect&, const Effect&) = default;
};

/// The layout the effect's genome must have: network_layout(cls, settings).
NetworkLayout effect_layout(const Effect& effect);

/// Empty if the effect can run (settings valid, genome structurally valid and fitting the
/// layout; recurrent genomes run too, the effect file refuses them), else what is wrong, naming
/// the field ("settings.ttl_min: ...", "genome: ...").
std::string check_effect(const Effect& effect);

class CheckedEffect {
public:
    /// A generic effect with default settings and a minimal genome of zero weights.
    CheckedEffect();
    /// The effect if check_effect accepts it, else nullopt with the reason in *error.
    static std::optional<CheckedEffect> check(Effect effect, std::string* error = nullptr);
    /// As check(), throwing std::invalid_argument with check_effect's message.
    static CheckedEffect check_or_throw(Effect effect);

    const Effect& get() const { return effect_; }
    const Effect* operator->() const { return &effect_; }
    /// A copy to edit; it must be checked again to become a CheckedEffect.
    Effect edit() const { return effect_; }

    friend bool operator==(const CheckedEffect&, const CheckedEffect&) = default;

private:
    explicit CheckedEffect(Effect effect) : effect_(std::move(effect)) {}
    Effect effect_;
};

}  // namespace neatfx::fx
