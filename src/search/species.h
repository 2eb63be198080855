// Speciation by compatibility distance (Stanley and Miikkulainen 2002, section 3.3):
// delta = c1*E/N + c2*D/N + c3*W, with E excess genes, D disjoint genes, W the mean weight
// difference of matching genes and N the gene count of the larger genome.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "neat/genome.h"
#include "neat/random.h"

namespace neatfx::search {

struct CompatibilitySettings {
    double c1 = 1.0;   ///< excess coefficient (2002: 1.0)
    double c2 = 1.0;   ///< disjoint coefficient (2002: 1.0)
    double c3 = 0.4;   ///< weight-difference coefficient (2002: 0.4)
    int small_genome = 20;  ///< N = 1 when both genomes have fewer genes than this (2002: 20)
    double activation_term = 0.0;  ///< added when the hidden activations differ (neatfx option)
};

/// Compatibility distance between two genomes, >= 0; 0 for identical genomes.
double compatibility_distance(const neat::Genome& a, const neat::Genome& b, const CompatibilitySettings& s);

struct Species {
    uint32_t id = 0;
    neat::Genome representative;        ///< a member of the previous generation (2002: random)
    std::vector<int> members;     ///< indices into the population's genome list
    double best_fitness = -std::numeric_limits<double>::infinity();  ///< best ever seen
    uint64_t last_improved = 0;   ///< generation of the last best-fitness improvement
    uint64_t created = 0;         ///< generation it appeared
};

struct SpeciationState {
    std::vector<Species> species;
    double threshold = 3.0;       ///< current delta_t
    uint32_t next_species_id = 0;
};

/// Puts each genome into the first species whose representative is within the threshold, or
/// into a new species; drops species left empty; then picks each species' next representative
/// at random among its members.
void speciate(std::span<const neat::Genome> genomes, SpeciationState& state,
              const CompatibilitySettings& settings, uint64_t generation, Rng& rng);

/// Moves the threshold by `step` towards the target species count, never below `min_threshold`.
void adjust_threshold(SpeciationState& state, int target_species, double step, double min_threshold);

}  // namespace neatfx::search
