// The step policy (evo/step.h).
#include "evo/step.h"

#include <algorithm>
#include <cmath>

namespace neatfx::evo {

std::string_view change_words(double strength) {
    if (!(strength > 0.0)) return "no change";
    if (strength < 0.75) return "small change";
    if (strength < 1.5) return "medium change";
    return "large change";
}

std::string_view steer_name(Steer s) {
    switch (s) {
        case Steer::AsSet: return "as-set";
        case Steer::FineTune: return "fine-tune";
        case Steer::MoreLikeThis: return "more-like-this";
        case Steer::SurpriseMe: return "surprise-me";
    }
    return "as-set";
}

std::optional<Steer> steer_from_name(std::string_view name) {
    for (int i = 0; i < kSteerCount; ++i)
        if (steer_name(static_cast<Steer>(i)) == name) return static_cast<Steer>(i);
    return std::nullopt;
}

StepSettings StepSettings::fine_tuned() const {
    StepSettings s = *this;
    s.fine_tune = true;
    return s;
}

StepSettings StepSettings::more_like_this() const {
    StepSettings s = *this;
    s.strength /= 1.0 / more_like_this_share;  // a division, as the editor's "a third" always was
    return s;
}

StepSettings StepSettings::surprise_me() const {
    StepSettings s = *this;
    s.strength = std::min(s.strength * surprise_me_share, kMaxStrength);
    return s;
}

StepSettings StepSettings::steered(Steer steer) const {
    switch (steer) {
        case Steer::AsSet: return *this;
        case Steer::FineTune: return fine_tuned();
        case Steer::MoreLikeThis: return more_like_this();
        case Steer::SurpriseMe: return surprise_me();
    }
    return *this;
}

std::string validate_step(const StepSettings& s) {
    const auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
    if (!in(s.strength, 0.0, kMaxStrength))
        return "step.strength: must be finite and in [0, " + std::to_string(static_cast<int>(kMaxStrength)) + "]";
    if (!in(s.fine_tune_share, 0.0, 1.0) || s.fine_tune_share == 0.0) return "step.fine_tune_share: must be in (0, 1]";
    if (!in(s.more_like_this_share, 0.0, 1.0) || s.more_like_this_share == 0.0 || s.more_like_this_share == 1.0)
        return "step.more_like_this_share: must be in (0, 1)";
    if (!in(s.surprise_me_share, 1.0, kMaxStrength) || s.surprise_me_share == 1.0)
        return "step.surprise_me_share: must be in (1, " + std::to_string(static_cast<int>(kMaxStrength)) + "]";
    if (!in(s.ladder, 1.0, 100.0)) return "step.ladder: must be in [1, 100]";
    return "";
}

StepSettings step_of(const BreedSettings& breed) {
    StepSettings s;
    s.strength = breed.strength;
    s.fine_tune = breed.refine;
    return s;
}

BreedSettings with_step(BreedSettings breed, const StepSettings& step) {
    breed.strength = step.strength;
    breed.refine = step.fine_tune;
    return breed;
}

}  // namespace neatfx::evo
