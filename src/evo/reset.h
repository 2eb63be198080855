// Reset: a batch of new random candidates, what the editor's reset, `neatfx gallery` and
// nfx_effect_reset_candidates all draw. Deterministic in the generator.
#pragma once

#include <span>
#include <vector>

#include "evo/asset.h"
#include "evo/pins.h"
#include "neat/activation.h"

namespace neatfx::evo {

/// A reset's minimal genome weights: uniform in +-kResetWeightRange, the bias's times
/// kResetBiasShare (chosen by `neatfx bench variety`: docs/architecture.md, "Resets").
inline constexpr double kResetWeightRange = 2.0;
inline constexpr double kResetBiasShare = 0.5;

/// `count` random effects of class `cls`: the designer-fixed fields of `settings`, every settings
/// gene drawn per candidate (evo/genes.h; `paper_layouts`: the paper's inputs and outputs) and
/// then the `pins` (checked: BreedError), and a minimal genome whose activation, drawn from
/// `allowed` (empty: the paper's Table I set), shapes the look from the start
/// (docs/architecture.md, "Resets"); each with a new id.
std::vector<EffectAsset> reset_candidates(fx::EffectClass cls, const fx::EffectSettings& settings,
                                          std::span<const neat::Activation> allowed, size_t count,
                                          Rng& rng, bool paper_layouts = false, std::span<const Pin> pins = {});

}  // namespace neatfx::evo
