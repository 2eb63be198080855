// Random candidates (evo/reset.h).
#include "evo/reset.h"

namespace neatfx::evo {

std::vector<EffectAsset> reset_candidates(fx::EffectClass cls, const fx::EffectSettings& settings,
                                          std::span<const neat::Activation> allowed, size_t count,
                                          Rng& rng) {
    const std::span<const neat::Activation> acts =
        allowed.empty() ? std::span<const neat::Activation>(neat::kPaperActivations) : allowed;
    std::vector<EffectAsset> out(count);
    for (auto& f : out) {
        fx::Effect e;
        e.cls = cls;
        e.settings = settings;
        const neat::Activation act = acts[rng.below(acts.size())];
        e.genome = neat::minimal_genome(fx::effect_layout(e).minimal(), act, neat::Activation::Identity,
                                        fx::kRandomEffectWeightRange, rng);
        f.effect = fx::CheckedEffect::check_or_throw(std::move(e));
        f.lineage.id = new_effect_id(rng);
    }
    return out;
}

}  // namespace neatfx::evo
