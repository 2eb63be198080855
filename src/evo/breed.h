// Breeding effect assets: the one operator behind the editor's new generation, `neatfx mutate
// | cross` and nfx_effect_mutate | cross. Each call is deterministic in its seed, keeps genomes
// feed-forward and fills in the child's lineage. Policy and defaults: docs/architecture.md.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "evo/asset.h"
#include "evo/pins.h"
#include "neat/mutation.h"

namespace neatfx::evo {

/// Misuse of an operator (parents of different classes, a bad strength); what() says why.
struct BreedError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// The rates every breeder starts with: the 2002 paper's weight mutation (0.8 of offspring,
/// each weight perturbed with probability 0.9 by a gaussian of 0.5, else replaced), structural
/// rates raised for nine offspring (add node 0.1, add connection 0.15), a new hidden activation
/// with probability 0.05 and a new output activation with kOutputActivationRate.
neat::MutationSettings default_mutation();

/// The chance that a mutation of strength 1 gives the outputs another function (chosen with
/// `neatfx bench evolve`: docs/architecture.md, "Guided variation").
extern const double kOutputActivationRate;

/// The largest strength validate_breed accepts; steered strengths (iec's Surprise me) are capped
/// at it.
inline constexpr double kMaxStrength = 100.0;

struct BreedSettings {
    /// Base rates and powers (feed_forward is ignored: effects are always feed-forward;
    /// allowed_activations also restricts the hidden activation of random candidates).
    neat::MutationSettings mutation = default_mutation();
    /// Scales every part of a mutation: perturbation size, replacement probability, structural,
    /// toggle and activation rates (rates capped at 1). 0 = clones; usual 0.1-3.
    double strength = 1.0;
    /// Refine: weights only (every weight perturbed by a small gaussian step, no replacements, no
    /// structure, activation kept), to fine-tune an almost-right effect.
    bool refine = false;
    /// Std-dev of refine's weight step (times strength); usual 0.01-0.2.
    double refine_power = 0.05;
    /// Keep the paper's network inputs and outputs: no mutation turns an option (Age, Rnd, T,
    /// Size, A, corner rise) on or off, and resets draw none.
    bool paper_layouts = false;
    /// Genes every child gets at the designer's value (evo/pins.h), after mutation and
    /// crossover, at strength 0 and under refine too; resets (editor_reset) draw them pinned.
    Pins pins;

    friend bool operator==(const BreedSettings&, const BreedSettings&) = default;
};

/// "" if every field is in range, else "evolution.FIELD: what is wrong": probabilities in [0, 1],
/// weight_perturb_power and refine_power in [0, 100], weight_limit in (0, 1000],
/// weight_replace_range in [0, 1000], add_connection_tries in [1, 1000], strength in [0, kMaxStrength],
/// allowed_activations known and without duplicates.
std::string validate_breed(const BreedSettings& settings);

/// The neat::MutationSettings a mutation runs with (strength and refine applied).
neat::MutationSettings effective_mutation(const BreedSettings& settings);

/// A mutated child of `parent`: its genome and, with their small schema rates, its settings genes
/// (a changed input set adds or drops those inputs' nodes), then the pinned genes set to their
/// pins. A mutation that changed nothing is followed by a weight mutation (nine slots are too few
/// to waste on a copy), except at strength 0, which clones; refine changes weights only. Lineage:
/// parents = {parent id}, generation + 1, an id from the seed. Throws BreedError for settings
/// validate_breed refuses.
EffectAsset mutate(const EffectAsset& parent, const BreedSettings& settings, uint64_t seed);

/// The NEAT crossover of `a` and `b` with equal fitness (matching genes drawn at random, disjoint
/// genes from both), not mutated. The child has a's settings, metadata and network layout (genes
/// of inputs a lacks are dropped: effects with other input sets still cross, aligned on the
/// inputs they share). Throws BreedError if the classes differ.
EffectAsset cross(const EffectAsset& a, const EffectAsset& b, uint64_t seed);

/// The effect at convex `weights` (finite, >= 0, summing to 1 within 1e-9) of `parts` (one class)
/// in genome space, for the slider gallery and its plane: the topology, activations and layout of
/// the part of the largest weight (the later of a tie), the weight of each of its connections the
/// weighted mean over the parts that have it (aligned by marking), and the settings as
/// blend_genes. A weight of 1 gives that part's effect exactly. Lineage: parents = the parts of
/// weight > 0. Throws BreedError for mixed classes or bad weights.
EffectAsset blend(std::span<const EffectAsset* const> parts, std::span<const double> weights, uint64_t seed);

/// blend of {a, b} at weights {1 - t, t}: the effect a share `t` (0..1) of the way from a to b.
EffectAsset blend(const EffectAsset& a, const EffectAsset& b, double t, uint64_t seed);

/// One offspring as the editor makes it: one parent is mutated; of several, a random pair of
/// distinct parents is crossed and the child mutated (with the pins, as mutate). `parents` must
/// not be empty.
EffectAsset offspring(std::span<const EffectAsset> parents, const BreedSettings& settings,
                      uint64_t seed);

}  // namespace neatfx::evo
