// The XOR experiment of Stanley and Miikkulainen 2002, section 4.1: population 150, sigmoid
// units, fitness (4 - sum |error|)^2, solved when all four outputs fall on the right side of 0.5.
// The paper reports 100 of 100 runs solved, 4,755 evaluations on average, 2.35 hidden nodes.
#pragma once

#include <cstdint>
#include <vector>

#include "neat/genome.h"
#include "search/population.h"

namespace neatfx::experiments {

struct XorRun {
    uint64_t seed = 0;
    bool solved = false;
    int generations = 0;       ///< generations evaluated, counting the one that solved it
    int64_t evaluations = 0;   ///< fitness evaluations until the first solver, inclusive
    int hidden_nodes = 0;      ///< hidden nodes of the winner (or best) genome
    int connections = 0;       ///< enabled connections of the winner
    uint64_t winner_hash = 0;  ///< genome_hash of the winner (determinism checks)
};

struct XorSummary {
    int runs = 0;
    int solved = 0;
    double mean_evaluations = 0, median_evaluations = 0;
    double mean_generations = 0, mean_hidden_nodes = 0;
    int64_t worst_evaluations = 0;  ///< most evaluations of any solved run
    uint64_t worst_seed = 0;
};

/// The settings the XOR experiment uses (2002 values where the paper gives them).
search::NeatSettings xor_settings();

/// (4 - sum |target - output|)^2, in [0, 16].
double xor_fitness(const neat::Genome& genome);

/// True when every output is on the right side of 0.5.
bool xor_solved(const neat::Genome& genome);

/// One run with `seed`, stopping at the first solver or after max_generations.
XorRun run_xor(uint64_t seed, const search::NeatSettings& settings, int max_generations = 500);

/// Aggregates runs (mean/median over solved runs).
XorSummary summarize(const std::vector<XorRun>& runs);

}  // namespace neatfx::experiments
