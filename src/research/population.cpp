#include "research/population.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace neatfx::neat {

Population::Population(const NeatSettings& s, const MinimalLayout& layout, Activation hidden,
                       Activation output, uint64_t seed)
    : settings(s), rng(seed) {
    speciation.threshold = s.compatibility_threshold;
    const int n = std::max(1, s.population_size);
    for (int i = 0; i < n; ++i)
        genomes.push_back(minimal_genome(layout, hidden, output, s.initial_weight_range, rng));
    fitness.assign(genomes.size(), 0.0);
}

void Population::evaluate(const std::function<double(const Genome&)>& fitness_of) {
    for (size_t i = 0; i < genomes.size(); ++i) fitness[i] = fitness_of(genomes[i]);
}

int Population::best_index() const {
    return static_cast<int>(std::max_element(fitness.begin(), fitness.end()) - fitness.begin());
}

std::vector<int> Population::offspring_quotas(const std::vector<double>& shared_fitness,
                                              const std::vector<bool>& allowed, int total) {
    const size_t n = shared_fitness.size();
    std::vector<int> quota(n, 0);
    double sum = 0.0;
    size_t allowed_count = 0;
    for (size_t i = 0; i < n; ++i)
        if (allowed[i]) sum += shared_fitness[i], ++allowed_count;
    if (allowed_count == 0) return quota;
    std::vector<double> exact(n, 0.0);
    for (size_t i = 0; i < n; ++i) {
        if (!allowed[i]) continue;
        // All-zero fitness (or a degenerate sum) shares equally instead of dividing by zero.
        exact[i] = (sum > 0.0 && std::isfinite(sum)) ? total * shared_fitness[i] / sum
                                                     : static_cast<double>(total) / allowed_count;
    }
    int assigned = 0;
    for (size_t i = 0; i < n; ++i) assigned += quota[i] = static_cast<int>(std::floor(exact[i]));
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    // Largest remainders first; ties go to the lower index so the result is deterministic.
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return (exact[a] - quota[a]) > (exact[b] - quota[b]);
    });
    for (size_t k = 0; assigned < total; k = (k + 1) % n) {
        if (!allowed[order[k]]) continue;
        ++quota[order[k]];
        ++assigned;
    }
    return quota;
}

void Population::next_generation() {
    const int size = std::max(1, settings.population_size);
    for (auto& f : fitness)
        if (!std::isfinite(f) || f < 0.0) f = 0.0;  // fitness is >= 0 by contract; be safe

    speciate(genomes, speciation, settings.compatibility, generation, rng);
    if (settings.dynamic_threshold)
        adjust_threshold(speciation, settings.target_species, settings.threshold_step,
                         settings.min_threshold);

    const int best = best_index();
    auto& all = speciation.species;
    std::vector<double> shared(all.size(), 0.0);
    std::vector<bool> allowed(all.size(), true);
    for (size_t s = 0; s < all.size(); ++s) {
        auto& sp = all[s];
        double top = 0.0;
        bool has_best = false;
        for (int m : sp.members) {
            top = std::max(top, fitness[m]);
            shared[s] += fitness[m] / sp.members.size();  // explicit fitness sharing
            has_best |= m == best;
        }
        if (top > sp.best_fitness) {
            sp.best_fitness = top;
            sp.last_improved = generation;
        }
        const bool stagnant = generation - sp.last_improved >= static_cast<uint64_t>(settings.stagnation_generations);
        allowed[s] = !stagnant || has_best;  // never drop the species of the best genome
    }
    if (fitness[best] > best_fitness_ever) {
        best_fitness_ever = fitness[best];
        best_improved = generation;
    }
    const int refocus = settings.population_stagnation_generations;
    if (refocus > 0 && all.size() > 2 && generation - best_improved > static_cast<uint64_t>(refocus)) {
        // Refocus on the two species with the best champions, then let the population try again.
        std::vector<size_t> order(all.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](size_t a, size_t b) { return all[a].best_fitness > all[b].best_fitness; });
        for (size_t k = 2; k < order.size(); ++k) allowed[order[k]] = false;
        allowed[order[0]] = allowed[order[1]] = true;
        best_improved = generation;
    }
    const std::vector<int> quota = offspring_quotas(shared, allowed, size);

    std::vector<Genome> next;
    next.reserve(size);
    const MutationSettings& ms = settings.mutation;
    for (size_t s = 0; s < all.size(); ++s) {
        if (quota[s] == 0) continue;
        std::vector<int> ranked = all[s].members;
        std::stable_sort(ranked.begin(), ranked.end(),
                         [&](int a, int b) { return fitness[a] > fitness[b]; });
        int made = 0;
        if (static_cast<int>(ranked.size()) > settings.elitism_min_species_size) {
            next.push_back(genomes[ranked[0]]);  // the champion, unchanged
            ++made;
        }
        const size_t pool = std::max<size_t>(
            1, static_cast<size_t>(std::ceil(settings.survival_threshold * ranked.size())));
        for (; made < quota[s]; ++made) {
            const int mom = ranked[rng.below(pool)];
            Genome child;
            if (pool == 1 || rng.chance(settings.mutate_only_prob)) {
                child = genomes[mom];
                mutate(child, ms, rng);
            } else {
                int dad = ranked[rng.below(pool)];
                if (all.size() > 1 && rng.chance(settings.interspecies_mate_prob)) {
                    const auto& other = all[rng.below(all.size())];
                    dad = other.members[rng.below(other.members.size())];
                }
                child = crossover(genomes[mom], fitness[mom], genomes[dad], fitness[dad],
                                  settings.crossover, rng);
                if (mom == dad || !rng.chance(settings.mate_only_prob)) mutate(child, ms, rng);
            }
            next.push_back(std::move(child));
        }
    }
    genomes = std::move(next);
    fitness.assign(genomes.size(), 0.0);
    ++generation;
}

}  // namespace neatfx::neat
