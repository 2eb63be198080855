// Reset: a batch of new random candidates, what the editor's reset, `neatfx gallery` and
// nfx_effect_reset_candidates all draw. Deterministic in the generator.
#pragma once

#include <span>
#include <vector>

#include "evo/asset.h"
#include "neat/activation.h"

namespace neatfx::evo {

/// `count` random minimal effects of class `cls` with `settings` (layout options included), each
/// with a hidden activation drawn from `allowed` (empty: the paper's Table I set) and a new id.
std::vector<EffectAsset> reset_candidates(fx::EffectClass cls, const fx::EffectSettings& settings,
                                          std::span<const neat::Activation> allowed, size_t count,
                                          Rng& rng);

}  // namespace neatfx::evo
