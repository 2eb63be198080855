// NEAT's selection between generations and the plain genome loop (search/population.h).
#include "search/population.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace neatfx::search {

Selection::Selection(const NeatSettings& s) : settings_(s) { speciation_.threshold = s.compatibility_threshold; }

std::vector<int> Selection::offspring_quotas(const std::vector<double>& shared_fitness,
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

std::vector<Birth> Selection::next_generation(std::span<const neat::Genome> genomes,
                                              std::span<const double> raw_fitness, Rng& rng) {
    const NeatSettings& settings = settings_;  // read only below
    const int size = std::max(1, settings.population_size);
    std::vector<double> fitness(raw_fitness.begin(), raw_fitness.end());
    fitness.resize(genomes.size(), 0.0);
    for (auto& f : fitness)
        if (!std::isfinite(f) || f < 0.0) f = 0.0;  // fitness is >= 0 by contract; be safe

    speciate(genomes, speciation_, settings.compatibility, generation_, rng);
    if (settings.dynamic_threshold)
        adjust_threshold(speciation_, settings.target_species, settings.threshold_step, settings.min_threshold);

    const int best = static_cast<int>(std::max_element(fitness.begin(), fitness.end()) - fitness.begin());
    auto& all = speciation_.species;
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
            sp.last_improved = generation_;
        }
        const bool stagnant = generation_ - sp.last_improved >= static_cast<uint64_t>(settings.stagnation_generations);
        allowed[s] = !stagnant || has_best;  // never drop the species of the best genome
    }
    if (fitness[best] > best_fitness_ever_) {
        best_fitness_ever_ = fitness[best];
        best_improved_ = generation_;
    }
    const int refocus = settings.population_stagnation_generations;
    if (refocus > 0 && all.size() > 2 && generation_ - best_improved_ > static_cast<uint64_t>(refocus)) {
        // Refocus on the two species with the best champions, then let the population try again.
        std::vector<size_t> order(all.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](size_t a, size_t b) { return all[a].best_fitness > all[b].best_fitness; });
        for (size_t k = 2; k < order.size(); ++k) allowed[order[k]] = false;
        allowed[order[0]] = allowed[order[1]] = true;
        best_improved_ = generation_;
    }
    const std::vector<int> quota = offspring_quotas(shared, allowed, size);

    std::vector<Birth> births;
    births.reserve(static_cast<size_t>(size));
    for (size_t s = 0; s < all.size(); ++s) {
        if (quota[s] == 0) continue;
        std::vector<int> ranked = all[s].members;
        std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) { return fitness[a] > fitness[b]; });
        int made = 0;
        if (static_cast<int>(ranked.size()) > settings.elitism_min_species_size) {
            births.push_back({ranked[0], -1, false});  // the champion, unchanged
            ++made;
        }
        const size_t pool = std::max<size_t>(
            1, static_cast<size_t>(std::ceil(settings.survival_threshold * ranked.size())));
        for (; made < quota[s]; ++made) {
            const int mom = ranked[rng.below(pool)];
            if (pool == 1 || rng.chance(settings.mutate_only_prob)) {
                births.push_back({mom, -1, true});
                continue;
            }
            int dad = ranked[rng.below(pool)];
            if (all.size() > 1 && rng.chance(settings.interspecies_mate_prob)) {
                const auto& other = all[rng.below(all.size())];
                dad = other.members[rng.below(other.members.size())];
            }
            births.push_back({mom, dad, mom == dad || !rng.chance(settings.mate_only_prob)});
        }
    }
    ++generation_;
    return births;
}

Population::Population(const NeatSettings& s, const neat::MinimalLayout& layout, neat::Activation hidden,
                       neat::Activation output, uint64_t seed)
    : selection(s), rng(seed) {
    const int n = std::max(1, s.population_size);
    for (int i = 0; i < n; ++i)
        genomes.push_back(neat::minimal_genome(layout, hidden, output, s.initial_weight_range, rng));
    fitness.assign(genomes.size(), 0.0);
}

void Population::evaluate(const std::function<double(const neat::Genome&)>& fitness_of) {
    for (size_t i = 0; i < genomes.size(); ++i) fitness[i] = fitness_of(genomes[i]);
}

int Population::best_index() const {
    return static_cast<int>(std::max_element(fitness.begin(), fitness.end()) - fitness.begin());
}

void Population::next_generation() {
    for (auto& f : fitness)
        if (!std::isfinite(f) || f < 0.0) f = 0.0;  // the crossover below reads it too
    const NeatSettings& settings = selection.settings();
    std::vector<neat::Genome> next;
    for (const Birth& b : selection.next_generation(genomes, fitness, rng)) {
        neat::Genome child = b.dad < 0 ? genomes[b.mom]
                                       : neat::crossover(genomes[b.mom], fitness[b.mom], genomes[b.dad],
                                                         fitness[b.dad], settings.crossover, rng);
        if (b.mutate) neat::mutate(child, settings.mutation, rng);
        next.push_back(std::move(child));
    }
    genomes = std::move(next);
    fitness.assign(genomes.size(), 0.0);
}

}  // namespace neatfx::search
