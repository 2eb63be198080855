// Helpers for the effect-file tests: evolved sample effects of every class and error capture.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/effect_file.h"
#include "neat/innovation.h"
#include "neat/mutation.h"

namespace neatfx::io::testing {

/// A random effect of `cls` mutated `rounds` times with high structural rates, so it has
/// hidden nodes and disabled genes; lineage and metadata filled in. options: the extra inputs
/// Age and T and the output A are on (a wider layout).
inline EffectFile sample_effect(fx::EffectClass cls, uint64_t seed, int rounds = 6,
                                bool options = false) {
    Rng rng(seed);
    EffectFile f;
    f.effect = fx::random_effect(cls, rng);
    if (options) {
        f.effect.settings.input_age = f.effect.settings.input_time = true;
        f.effect.settings.output_alpha = true;
        f.effect.genome = neat::minimal_genome(fx::effect_layout(f.effect).minimal(),
                                               neat::Activation::Sine, neat::Activation::Identity,
                                               1.0, rng);
    }
    auto history = neat::InnovationHistory::for_layout(fx::effect_layout(f.effect).minimal());
    neat::MutationSettings m;
    m.add_node_prob = 0.7;
    m.add_connection_prob = 0.7;
    for (int r = 0; r < rounds; ++r) neat::mutate(f.effect.genome, m, history, rng);
    f.lineage.id = new_effect_id(rng);
    f.lineage.parents = {"00000000000000aa", "00000000000000bb"};
    f.lineage.generation = static_cast<uint64_t>(rounds);
    f.metadata = {"sample " + std::to_string(seed), "tests", "line one\nline two \"quoted\""};
    return f;
}

/// The EffectFileError message effect_from_text throws for `text`, or "" if it loads.
inline std::string text_error(std::string_view text) {
    try {
        (void)effect_from_text(text);
    } catch (const EffectFileError& e) {
        return e.what();
    }
    return "";
}

/// The same for a JSON object.
inline std::string json_error(const nlohmann::json& j) {
    try {
        (void)effect_from_json(j);
    } catch (const EffectFileError& e) {
        return e.what();
    }
    return "";
}

}  // namespace neatfx::io::testing
