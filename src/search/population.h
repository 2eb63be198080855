// The NEAT generational loop (Stanley and Miikkulainen 2002, sections 3.3-3.4): speciation,
// explicit fitness sharing, stagnation, elitism, and reproduction that keeps the population
// size exactly constant. `Selection` makes NEAT's choices (who breeds with whom) whatever the
// individuals carry besides a genome; `Population` is the plain loop over genomes (XOR).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "neat/crossover.h"
#include "neat/genome.h"
#include "neat/mutation.h"
#include "neat/random.h"
#include "search/species.h"

namespace neatfx::search {

struct NeatSettings {
    int population_size = 150;          ///< kept exactly, every generation
    double initial_weight_range = 1.0;  ///< minimal genomes' weights uniform in +-this
    neat::MutationSettings mutation;
    neat::CrossoverSettings crossover;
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

/// One child of the next generation, by index into the evaluated one. `dad` < 0: a child of
/// `mom` alone, a copy (a champion kept unchanged, `mutate` false) or a mutant; otherwise the
/// crossover of `mom` and `dad` (either may be the fitter), mutated when `mutate`.
struct Birth {
    int mom = 0;
    int dad = -1;
    bool mutate = true;
};

/// NEAT's choices between two generations: speciation, sharing, stagnation, elitism, quotas and
/// parents. The caller makes the children (genomes, or whole effects around them).
class Selection {
public:
    explicit Selection(const NeatSettings& settings);

    /// Speciates the evaluated `genomes` (fitness >= 0; NaN and negatives count as 0) and gives
    /// the next generation's births, exactly settings.population_size of them (at least 1),
    /// drawing the parents from `rng`.
    std::vector<Birth> next_generation(std::span<const neat::Genome> genomes, std::span<const double> fitness,
                                       Rng& rng);

    const NeatSettings& settings() const { return settings_; }
    const SpeciationState& speciation() const { return speciation_; }
    uint64_t generation() const { return generation_; }

    /// How many offspring each species gets: shares of the summed shared fitness, rounded by
    /// largest remainder so they add up to exactly `total`. Stagnant species (flagged) get none.
    static std::vector<int> offspring_quotas(const std::vector<double>& shared_fitness,
                                             const std::vector<bool>& allowed, int total);

private:
    NeatSettings settings_;
    SpeciationState speciation_;
    uint64_t generation_ = 0;
    double best_fitness_ever_ = -1.0;
    uint64_t best_improved_ = 0;  ///< generation the best fitness last improved
};

/// The loop over plain genomes: children by neat::mutate and neat::crossover.
struct Population {
    std::vector<neat::Genome> genomes;
    std::vector<double> fitness;  ///< set by the caller before next_generation(); >= 0
    Selection selection;  ///< holds the settings
    Rng rng;

    /// settings.population_size minimal genomes of `layout` with random weights.
    Population(const NeatSettings& settings, const neat::MinimalLayout& layout, neat::Activation hidden,
               neat::Activation output, uint64_t seed);

    /// Calls `fitness_of` for every genome in order and stores the results.
    void evaluate(const std::function<double(const neat::Genome&)>& fitness_of);

    /// Replaces the evaluated generation by its offspring (Selection::next_generation).
    void next_generation();

    /// Index of the fittest genome of the current (evaluated) generation.
    int best_index() const;
};

}  // namespace neatfx::search
