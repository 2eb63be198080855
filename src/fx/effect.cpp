// Effect checks and CheckedEffect (fx/effect.h).
#include "fx/effect.h"

#include <stdexcept>

#include "neat/activation.h"

namespace neatfx::fx {

NetworkLayout effect_layout(const Effect& effect) {
    return network_layout(effect.cls, effect.settings);
}

std::string check_effect(const Effect& effect) {
    if (static_cast<int>(effect.cls) >= kEffectClassCount) return "class: unknown class";
    if (std::string err = validate_settings(effect.settings); !err.empty())
        return "settings." + err;
    if (std::string err = neat::check_genome(effect.genome, /*feed_forward=*/false); !err.empty())
        return "genome: " + err;
    return check_layout(effect.genome, effect_layout(effect));
}

CheckedEffect::CheckedEffect() {
    Rng rng(0);
    effect_.genome = neat::minimal_genome(effect_layout(effect_).minimal(), neat::Activation::Tanh,
                                          neat::Activation::Identity, 0.0, rng);
}

std::optional<CheckedEffect> CheckedEffect::check(Effect effect, std::string* error) {
    std::string err = check_effect(effect);
    if (err.empty()) return CheckedEffect(std::move(effect));
    if (error) *error = std::move(err);
    return std::nullopt;
}

CheckedEffect CheckedEffect::check_or_throw(Effect effect) {
    std::string err = check_effect(effect);
    if (!err.empty()) throw std::invalid_argument(err);
    return CheckedEffect(std::move(effect));
}

}  // namespace neatfx::fx
