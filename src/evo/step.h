// The step policy: how far the editor's offspring move from their parents. One record with
// defaults, a validator and the derived variants the editor's buttons, `neatfx offspring --steer`
// and nfx_effect_offspring_steered ask for (fine-tune, more like this, surprise me), as
// SharpNEAT's asexual reproduction settings are (docs/architecture.md, "Guided variation").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "evo/breed.h"

namespace neatfx::evo {

/// The designer's strength words, as the strength control offers them.
inline constexpr double kSmallChange = 0.5, kMediumChange = 1.0, kLargeChange = 2.0;
/// "small change" (below 0.75), "medium change" (below 1.5) or "large change"; "no change" at 0.
std::string_view change_words(double strength);

/// How a new generation moves from its parents, on top of the strength control.
enum class Steer : uint8_t {
    AsSet,         ///< the strength control's step
    FineTune,      ///< weights only, at StepSettings::fine_tune_share of the step
    MoreLikeThis,  ///< StepSettings::more_like_this_share of it: variations close to the pick
    SurpriseMe,    ///< StepSettings::surprise_me_share times it (at most kMaxStrength): far jumps
};
inline constexpr int kSteerCount = 4;
/// "as-set", "fine-tune", "more-like-this", "surprise-me" and the inverse.
std::string_view steer_name(Steer s);
std::optional<Steer> steer_from_name(std::string_view name);

struct StepSettings {
    /// The designer's step (BreedSettings::strength): 0 clones, the words above, at most kMaxStrength.
    double strength = kMediumChange;
    /// Weights only (BreedSettings::refine): small steps that still differ.
    bool fine_tune = false;
    double fine_tune_share = 0.5;             ///< fine-tune steps this share of the strength's step
    double more_like_this_share = 1.0 / 3.0;  ///< "more like this" scales the strength by it
    double surprise_me_share = 4.0;           ///< "surprise me" scales the strength by it
    /// The picks' target steps run from 1/ladder to ladder times the step: pick j of n aims at
    /// the step x ladder^(2j/(n-1)-1), some subtle, some bold.
    double ladder = 3.0;

    /// The derived variants (the rest as here).
    StepSettings fine_tuned() const;
    StepSettings more_like_this() const;
    StepSettings surprise_me() const;
    StepSettings steered(Steer s) const;
    /// The behaviour step, in units of kStepFloors x the parent's noise floor.
    double behaviour_step() const { return strength * (fine_tune ? fine_tune_share : 1.0); }

    friend bool operator==(const StepSettings&, const StepSettings&) = default;
};

/// "" if every field is in range, else "step.FIELD: what is wrong": strength in [0, kMaxStrength],
/// the shares finite and > 0 (fine-tune's at most 1, more like this below 1, surprise me above 1),
/// the ladder finite and in [1, 100].
std::string validate_step(const StepSettings& s);

/// The step of `breed` (its strength and refine, the policy's defaults) and `breed` with `step`'s
/// strength and fine-tune.
StepSettings step_of(const BreedSettings& breed);
BreedSettings with_step(BreedSettings breed, const StepSettings& step);

}  // namespace neatfx::evo
