// NEAT crossover aligned by historical markings (Stanley and Miikkulainen 2002, section 3.2,
// Fig. 4): matching genes are inherited from either parent at random; disjoint and excess genes
// from the fitter parent, or from both when the fitnesses are equal; a gene disabled in either
// parent is disabled in the child with probability disable_prob (0.75).
#pragma once

#include <span>

#include "neat/genome.h"
#include "neat/random.h"

namespace neatfx::neat {

struct CrossoverSettings {
    double disable_prob = 0.75;  ///< a gene disabled in either parent stays disabled (2002: 0.75)
    bool feed_forward = true;    ///< drop inherited genes that would close a cycle
};

/// One offspring of parents a and b with their fitnesses (higher is fitter).
Genome crossover(const Genome& a, double fitness_a, const Genome& b, double fitness_b,
                 const CrossoverSettings& settings, Rng& rng);

/// Multi-parent crossover beyond the paper: folds the parents in order, each step treating the
/// child so far and the next parent as equally fit, so every parent's genes can reach the
/// child. parents must not be empty; one parent gives a copy.
Genome crossover_many(std::span<const Genome* const> parents, const CrossoverSettings& settings,
                      Rng& rng);

}  // namespace neatfx::neat
