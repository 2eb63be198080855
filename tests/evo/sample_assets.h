// Sample effect assets for the tests: evolved effects of every class with lineage and metadata.
#pragma once

#include <string>

#include "evo/asset.h"
#include "neat/mutation.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::evo::testing {

/// A random effect of `cls` mutated `rounds` times with high structural rates, so it has
/// hidden nodes and disabled genes; lineage and metadata filled in. options: the extra inputs
/// Age and T and the output A are on (a wider layout).
inline EffectAsset sample_effect(fx::EffectClass cls, uint64_t seed, int rounds = 6,
                                 bool options = false) {
    Rng rng(seed);
    fx::Effect e = neatfx::fixtures::minimal_effect(cls, rng).edit();
    if (options) {
        e.settings.input_age = e.settings.input_time = true;
        e.settings.output_alpha = true;
        e.genome = neat::minimal_genome(fx::effect_layout(e).minimal(), neat::Activation::Sine,
                                        neat::Activation::Identity, 1.0, rng);
    }
    neat::MutationSettings m;
    m.add_node_prob = 0.7;
    m.add_connection_prob = 0.7;
    for (int r = 0; r < rounds; ++r) neat::mutate(e.genome, m, rng);
    EffectAsset f;
    f.effect = fx::CheckedEffect::check_or_throw(std::move(e));
    f.lineage.id = new_effect_id(rng);
    f.lineage.parents = {"00000000000000aa", "00000000000000bb"};
    f.lineage.generation = static_cast<uint64_t>(rounds);
    f.metadata = {"sample " + std::to_string(seed), "tests", "line one\nline two \"quoted\""};
    return f;
}

}  // namespace neatfx::evo::testing
