// The effect asset: an effect together with where it came from (lineage) and free text
// (metadata): what an effect file holds, what a session shows in a cell, what a game breeds.
// io/ turns it into files; evo/breed.h makes new ones from old.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fx/effect.h"
#include "neat/random.h"

namespace neatfx::evo {

inline constexpr size_t kMaxMetadataBytes = 64u << 10;  ///< bytes per metadata string
inline constexpr size_t kMaxIdBytes = 256;              ///< bytes per lineage id
inline constexpr size_t kMaxParents = 64;               ///< lineage parents per effect

struct Metadata {
    std::string name, author, notes;  ///< free UTF-8 text, each at most kMaxMetadataBytes

    friend bool operator==(const Metadata&, const Metadata&) = default;
};

struct Lineage {
    std::string id;                    ///< this effect's id ("" = none; new_effect_id makes one)
    std::vector<std::string> parents;  ///< ids of the effects it was bred from (0, 1 or 2)
    uint64_t generation = 0;           ///< 0 for a random effect, max(parents) + 1 for offspring

    friend bool operator==(const Lineage&, const Lineage&) = default;
};

struct EffectAsset {
    fx::CheckedEffect effect;
    Metadata metadata;
    Lineage lineage;

    friend bool operator==(const EffectAsset&, const EffectAsset&) = default;
};

/// A fresh lineage id: 16 lower-case hex digits from `rng`.
std::string new_effect_id(Rng& rng);

/// True if `id` is a valid lineage id: at most kMaxIdBytes of letters, digits, '-', '_', '.'.
bool valid_effect_id(const std::string& id);

}  // namespace neatfx::evo
