// Random candidates (evo/reset.h).
#include "evo/reset.h"

#include "evo/breed.h"
#include "evo/genes.h"
#include "neat/markings.h"

namespace neatfx::evo {

std::vector<EffectAsset> reset_candidates(fx::EffectClass cls, const fx::EffectSettings& settings,
                                          std::span<const neat::Activation> allowed, size_t count,
                                          Rng& rng, bool paper_layouts, std::span<const Pin> pins) {
    if (std::string err = check_pins(pins, cls); !err.empty()) throw BreedError(err);
    const std::span<const neat::Activation> acts =
        allowed.empty() ? std::span<const neat::Activation>(neat::kPaperActivations) : allowed;
    std::vector<EffectAsset> out(count);
    for (auto& f : out) {
        fx::Effect e;
        e.cls = cls;
        e.settings = settings;
        draw_genes(e.settings, cls, paper_layouts, rng);
        apply_pins(e.settings, pins);
        // The chosen function at the outputs, so it shapes the look from the start; position
        // weights wide enough to reach its curves, the bias half as wide so that where a
        // particle is matters more than one constant push (docs/architecture.md, "Resets").
        const neat::Activation act = acts[rng.below(acts.size())];
        e.genome = neat::minimal_genome(fx::effect_layout(e).minimal(), act, act, kResetWeightRange, rng);
        const neat::NodeId bias = neat::io_node_id(neat::NodeKind::Bias, "bias");
        for (auto& c : e.genome.connections)
            if (c.in == bias) c.weight *= kResetBiasShare;
        f.effect = fx::CheckedEffect::check_or_throw(std::move(e));
        f.lineage.id = new_effect_id(rng);
    }
    return out;
}

}  // namespace neatfx::evo
