// Random effects and effect checks.
#include "fx/effect.h"

#include "neat/activation.h"

namespace neatfx::fx {

Effect random_effect(EffectClass cls, Rng& rng, std::optional<neat::Activation> hidden) {
    Effect e;
    e.cls = cls;
    e.settings = default_settings(cls);
    const neat::Activation act =
        hidden ? *hidden : neat::kPaperActivations[rng.below(neat::kPaperActivations.size())];
    e.genome = neat::minimal_genome(effect_layout(e).minimal(), act, neat::Activation::Identity,
                                    kRandomEffectWeightRange, rng);
    return e;
}

NetworkLayout effect_layout(const Effect& effect) {
    return network_layout(effect.cls, effect.settings);
}

std::string check_effect(const Effect& effect) {
    if (static_cast<int>(effect.cls) >= kEffectClassCount) return "class: unknown class";
    if (std::string err = validate_settings(effect.settings); !err.empty())
        return "settings." + err;
    if (std::string err = neat::check_genome(effect.genome, false); !err.empty())
        return "genome: " + err;
    return check_layout(effect.genome, effect_layout(effect));
}

}  // namespace neatfx::fx
