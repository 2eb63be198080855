// The NEAT generational loop (Stanley and Miikkulainen 2002, sections 3.3-3.4): speciation,
// explicit fitness sharing, stagnation, elitism, and reproduction that keeps the population
// size exactly constant, even for the editor's population of nine.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "neat/crossover.h"
#include "neat/genome.h"
#include "neat/mutation.h"
#include "neat/random.h"
#include "research/species.h"

namespace neatfx::neat {

struct NeatSettings {
    int population_size = 150;          ///< kept exactly, every generation
    double initial_weight_range = 1.0;  ///< minimal genomes' weights uniform in +-this
    MutationSettings mutation;
    CrossoverSettings crossover;
    CompatibilitySettings compatibility;
    double compatibility_threshold = 3.0;  ///< initial delta_t (2002: 3.0)
    bool dynamic_threshold = false;     ///< steer delta_t towards target_species
    int target_species = 10;
    double threshold_step = 0.3;
    double min_threshold = 0.3;
    int stagnation_generations = 15;    ///< a species not improving this long stops breeding (2002: 15)
    /// When the best fitness has not improved for this many generations, only the two best
    /// species breed (2002: 20); 0 turns the rule off.
    int population_stagnation_generations = 20;
    int elitism_min_species_size = 5;   ///< champions of species larger than this copy unchanged (2002: 5)
    double survival_threshold = 0.2;    ///< top fraction of a species that may breed
    double mutate_only_prob = 0.25;     ///< offspring from mutation alone, no crossover (2002: 0.25)
    double mate_only_prob = 0.2;        ///< crossover offspring left unmutated
    double interspecies_mate_prob = 0.001;  ///< second parent from another species (2002: 0.001)
};

struct Population {
    NeatSettings settings;
    std::vector<Genome> genomes;
    std::vector<double> fitness;  ///< set by the caller before next_generation(); >= 0
    SpeciationState speciation;
    Rng rng;
    uint64_t generation = 0;
    double best_fitness_ever = -1.0;
    uint64_t best_improved = 0;  ///< generation the best fitness last improved

    /// settings.population_size minimal genomes of `layout` with random weights.
    Population(const NeatSettings& settings, const MinimalLayout& layout, Activation hidden,
               Activation output, uint64_t seed);

    /// Calls `fitness_of` for every genome in order and stores the results.
    void evaluate(const std::function<double(const Genome&)>& fitness_of);

    /// Speciates the evaluated generation, then replaces it by its offspring.
    void next_generation();

    /// Index of the fittest genome of the current (evaluated) generation.
    int best_index() const;

    /// How many offspring each species gets: shares of the summed shared fitness, rounded by
    /// largest remainder so they add up to exactly `total`. Stagnant species (flagged) get none.
    static std::vector<int> offspring_quotas(const std::vector<double>& shared_fitness,
                                             const std::vector<bool>& allowed, int total);
};

}  // namespace neatfx::neat
