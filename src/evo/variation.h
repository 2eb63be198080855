// Guided variation: the nine a designer sees are chosen, not just drawn. A pool of mutants and
// crossovers (or of random candidates, for a reset) is simulated and described; duds and near-
// copies are rejected; the picks spread out, each about a chosen behaviour step from its parent
// (docs/architecture.md, "Guided variation"). Deterministic in the seed.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "evo/breed.h"
#include "evo/descriptor.h"
#include "evo/designer_model.h"
#include "evo/step.h"
#include "net/thread_pool.h"

namespace neatfx::evo {

/// What makes a dud, by the descriptor: not finite, nothing left to see at the later time,
/// frozen in a point, everything gone at once, too dark, or too faint (little of its view lit).
struct DudThresholds {
    float min_alive = 0.01f;       ///< live share at the later snapshot
    float min_brightness = 0.05f;  ///< max(r, g, b) x alpha, mean over the elements
    float min_motion = 0.03f;      ///< speed (units/s) or extent (units), whichever is larger
    float min_coverage = 0.06f;    ///< Snapshot::coverage at the later snapshot
};

/// "" if `d` is fine, else why it is a dud ("nothing to see", "frozen", ...).
const char* dud_reason(const Descriptor& d, const DudThresholds& t = {});

/// The behaviour distance between an effect and itself run with another seed (the noise floor
/// that any step must clear to be seen as a change).
double noise_floor(const fx::CheckedEffect& effect);

/// One behaviour step of strength 1, in noise floors of the parent (chosen with `neatfx bench
/// evolve`: docs/architecture.md).
inline constexpr double kStepFloors = 3.0;

struct VariationOptions {
    size_t pool = 40;  ///< candidates simulated per call (more: better picks, slower)
    /// Behaviour step in units of kStepFloors x the parent's noise floor (StepSettings::
    /// behaviour_step). Must be finite and > 0.
    double step = 1.0;
    double ladder = StepSettings{}.ladder;  ///< the picks' steps span step / ladder .. step x ladder
    /// The designer model (optional): no pick lies within its parent's noise floor of a rejected
    /// candidate, and while the model is trusted kModelPicks of the picks are the pool's closest
    /// to Thompson-style draws of its target, one is a structural mutant, and the rest spread.
    const Listening* listening = nullptr;
};

/// Picks of a trusted model's nine (of eight offspring): the rest are a structural mutant (an
/// added node or connection: NEAT's complexification goes on) and spread picks.
inline constexpr size_t kModelPicks = 5;

/// One in this many of a breeding pool is a reset immigrant (chosen with `neatfx bench evolve`:
/// docs/architecture.md, "Guided variation").
extern const size_t kImmigrantEvery;

/// A candidate of a breeding pool: the child, the parent its step is measured from, and its
/// group (the mutants and immigrants of parent p are group p, crossovers of two parents group P).
struct PoolMember {
    EffectAsset child;
    size_t parent = 0;
    size_t group = 0;
};

/// What diverse_offspring picks from: `size` children of `parents` (not empty), each at a
/// strength spread log-uniformly over 0.2-4 times breed.strength x `step` x 2^`round`: mutants of
/// each parent in turn, with several parents every third a crossover of two, and every
/// kImmigrantEvery-th a reset immigrant (a parent crossed with a fresh reset candidate, mutated;
/// none under refine, which changes weights only).
std::vector<PoolMember> breeding_pool(std::span<const EffectAsset> parents, size_t size,
                                      const BreedSettings& breed, double step, int round, Rng& rng);

/// `count` offspring of `parents` (one: mutants; several: crossovers and mutants of each), picked
/// from the pool to lie about `options.step` from their parent and apart from each other; a
/// kept parent is not among them. `breed` gives the rates (its strength is varied in the pool).
std::vector<EffectAsset> diverse_offspring(std::span<const EffectAsset> parents, size_t count,
                                           const BreedSettings& breed, const VariationOptions& options,
                                           uint64_t seed, net::ThreadPool* pool = nullptr);

/// `count` random candidates of class `cls` (evo::reset_candidates' draws, with the allowed
/// activations, layouts and pins of `breed`) picked from a pool to be no duds and as unlike each
/// other as possible.
std::vector<EffectAsset> diverse_reset(fx::EffectClass cls, const fx::EffectSettings& settings,
                                       const BreedSettings& breed, size_t count, const VariationOptions& options,
                                       uint64_t seed, net::ThreadPool* pool = nullptr);

/// The editor's offspring, which the CLI and the C API share: `count` children of `parents` at
/// the step of `breed` (step_of: 0 clones; 1 the default step; refine: weights only, at
/// StepSettings::fine_tune_share of it), picked by diverse_offspring from a pool of the default
/// size; `listening` (optional) is what the designer did so far (VariationOptions).
std::vector<EffectAsset> editor_offspring(std::span<const EffectAsset> parents, size_t count,
                                          const BreedSettings& breed, uint64_t seed, net::ThreadPool* pool = nullptr,
                                          const Listening* listening = nullptr);

/// The editor's new generation, which iec::Session::new_generation and nfx_breeder_choose share:
/// `count` candidates, the first parent unchanged first when `keep_first`, then editor_offspring
/// of `parents` at the step of `breed` steered by `steer`, listening to `listening` (optional).
std::vector<EffectAsset> editor_generation(std::span<const EffectAsset> parents, size_t count, bool keep_first,
                                           const BreedSettings& breed, Steer steer, uint64_t seed,
                                           net::ThreadPool* pool = nullptr, const Listening* listening = nullptr);

/// The end of the slider toward the designer model's aim from `parent`: of a breeding pool of
/// `parent` at twice the step of `breed` (the slider's nine cover the way there), the candidate
/// that is no dud, lies beyond the parent's noise floor and off every rejected one, and that the
/// model puts closest to its estimate. nullopt while the model is not trusted, or when no
/// candidate qualifies.
std::optional<EffectAsset> aimed_mutant(const EffectAsset& parent, const BreedSettings& breed, const Listening& listening,
                                        uint64_t seed, net::ThreadPool* pool = nullptr);

/// The editor's reset: `count` random candidates of class `cls` by diverse_reset, with the
/// allowed activations, layouts and pins of `breed`.
std::vector<EffectAsset> editor_reset(fx::EffectClass cls, const fx::EffectSettings& settings,
                                      const BreedSettings& breed, size_t count, uint64_t seed,
                                      net::ThreadPool* pool = nullptr);

}  // namespace neatfx::evo
