// A test fixture: an effect of a class with default settings and a minimal genome (weights uniform
// in +-1, identity outputs), the plain effect many tests build on. Not a start a designer gets:
// the editor's, the CLI's and the C API's one start is evo::editor_reset.
#pragma once

#include <optional>
#include <utility>

#include "fx/effect.h"
#include "neat/activation.h"
#include "neat/random.h"

namespace neatfx::fixtures {

/// Default settings of `cls` and a minimal genome whose hidden activation is `hidden`, or one of
/// the paper's Table I set drawn from `rng`.
inline fx::CheckedEffect minimal_effect(fx::EffectClass cls, Rng& rng, std::optional<neat::Activation> hidden = std::nullopt) {
    fx::Effect e;
    e.cls = cls;
    e.settings = fx::default_settings(cls);
    const neat::Activation act =
        hidden ? *hidden : neat::kPaperActivations[rng.below(neat::kPaperActivations.size())];
    e.genome = neat::minimal_genome(fx::effect_layout(e).minimal(), act, neat::Activation::Identity, 1.0, rng);
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

}  // namespace neatfx::fixtures
