// Breeding operators on effect files, shared by the CLI, the C API and the editor: mutate one
// effect, cross two. Both are deterministic given their seed and fill in the child's lineage.
#pragma once

#include <cstdint>

#include "io/effect_file.h"

namespace neatfx::io {

/// A mutated copy of `parent`: NEAT mutation (weights, add node, add connection, toggles) with
/// neat::MutationSettings scaled by `strength` (1 = default; weight perturbation power and the
/// structural rates are multiplied by it, rates capped at 1; 0 = an unchanged genome). The child
/// stays feed-forward and keeps class, settings and metadata; lineage: parents = {parent id},
/// generation + 1, a new id from the seed. New innovations are numbered above the parent's.
/// Throws EffectFileError if strength is negative or not finite, or the parent is invalid.
EffectFile mutate_effect(const EffectFile& parent, uint64_t seed, double strength = 1.0);

/// NEAT crossover of `a` and `b` with equal fitness (matching genes drawn at random, disjoint and
/// excess genes from both). The child has a's class, settings and metadata; lineage: parents =
/// {a id, b id}, generation max + 1, a new id. Throws EffectFileError if the classes or network
/// layouts differ ("cross: a is beam, b is plane").
EffectFile cross_effects(const EffectFile& a, const EffectFile& b, uint64_t seed);

}  // namespace neatfx::io
