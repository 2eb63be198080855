#include "research/xor.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "research/graph_walk.h"

namespace neatfx::experiments {

namespace {

constexpr std::array<std::array<float, 2>, 4> kInputs = {{{0, 0}, {0, 1}, {1, 0}, {1, 1}}};
constexpr std::array<float, 4> kTargets = {0, 1, 1, 0};

std::array<float, 4> outputs_of(const neat::Genome& genome) {
    const auto net = net::GraphWalkNetwork::build(genome);
    std::vector<float> values(net.num_values);
    std::array<float, 4> out{};
    for (size_t k = 0; k < 4; ++k) net.activate(kInputs[k], std::span(&out[k], 1), values);
    return out;
}

bool all_on_the_right_side(const std::array<float, 4>& out) {
    for (size_t k = 0; k < 4; ++k)
        if ((out[k] > 0.5f) != (kTargets[k] > 0.5f)) return false;
    return true;
}

double fitness_of(const std::array<float, 4>& out) {
    double error = 0.0;
    for (size_t k = 0; k < 4; ++k) error += std::fabs(kTargets[k] - out[k]);
    return (4.0 - error) * (4.0 - error);
}

}  // namespace

search::NeatSettings xor_settings() {
    search::NeatSettings s;
    s.population_size = 150;
    // Tuned over 100 seeds (mean evaluations, lower is better): the original NEAT code's weight
    // mutation power 2.5 (0.5: ~15,000), the 2002 paper's large-population add-link rate 0.3
    // (0.05: ~5,400), and delta_t steered towards 10 species instead of a fixed 3.0.
    s.mutation.weight_perturb_power = 2.5;
    s.mutation.add_connection_prob = 0.3;
    s.dynamic_threshold = true;
    s.target_species = 10;
    s.mutation.feed_forward = true;
    s.crossover.feed_forward = true;
    return s;
}

double xor_fitness(const neat::Genome& genome) { return fitness_of(outputs_of(genome)); }

bool xor_solved(const neat::Genome& genome) { return all_on_the_right_side(outputs_of(genome)); }

XorRun run_xor(uint64_t seed, const search::NeatSettings& settings, int max_generations) {
    const std::string in[] = {"x0", "x1"}, out[] = {"xor"};
    const neat::MinimalLayout layout = neat::MinimalLayout::named(in, out);
    search::Population pop(settings, layout, neat::Activation::Sigmoid, neat::Activation::Sigmoid, seed);
    XorRun run;
    run.seed = seed;
    for (int gen = 0; gen < max_generations; ++gen) {
        run.generations = gen + 1;
        for (size_t i = 0; i < pop.genomes.size(); ++i) {
            ++run.evaluations;
            const auto out = outputs_of(pop.genomes[i]);
            pop.fitness[i] = fitness_of(out);
            if (all_on_the_right_side(out)) {
                const auto& winner = pop.genomes[i];
                run.solved = true;
                run.hidden_nodes = winner.num_hidden();
                run.connections = winner.num_enabled_connections();
                run.winner_hash = neat::genome_hash(winner);
                return run;
            }
        }
        if (gen + 1 < max_generations) pop.next_generation();
    }
    const auto& best = pop.genomes[pop.best_index()];
    run.hidden_nodes = best.num_hidden();
    run.connections = best.num_enabled_connections();
    run.winner_hash = neat::genome_hash(best);
    return run;
}

XorSummary summarize(const std::vector<XorRun>& runs) {
    XorSummary s;
    s.runs = static_cast<int>(runs.size());
    std::vector<int64_t> evals;
    double hidden = 0, gens = 0;
    for (const auto& r : runs) {
        if (!r.solved) continue;
        ++s.solved;
        evals.push_back(r.evaluations);
        hidden += r.hidden_nodes;
        gens += r.generations;
        if (r.evaluations > s.worst_evaluations) s.worst_evaluations = r.evaluations, s.worst_seed = r.seed;
    }
    if (s.solved == 0) return s;
    std::sort(evals.begin(), evals.end());
    double total = 0;
    for (auto e : evals) total += static_cast<double>(e);
    s.mean_evaluations = total / s.solved;
    const size_t mid = evals.size() / 2;
    s.median_evaluations = evals.size() % 2 ? static_cast<double>(evals[mid])
                                            : 0.5 * static_cast<double>(evals[mid - 1] + evals[mid]);
    s.mean_generations = gens / s.solved;
    s.mean_hidden_nodes = hidden / s.solved;
    return s;
}

}  // namespace neatfx::experiments
