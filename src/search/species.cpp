#include "search/species.h"

#include <algorithm>
#include <cmath>

namespace neatfx::search {

double compatibility_distance(const neat::Genome& a, const neat::Genome& b, const CompatibilitySettings& s) {
    const auto& ca = a.connections;
    const auto& cb = b.connections;
    size_t i = 0, j = 0;
    int matching = 0, disjoint = 0, excess = 0;
    double weight_diff = 0.0;
    while (i < ca.size() && j < cb.size()) {
        if (ca[i].innovation == cb[j].innovation) {
            weight_diff += std::fabs(ca[i].weight - cb[j].weight);
            ++matching, ++i, ++j;
        } else if (ca[i].innovation < cb[j].innovation) {
            ++disjoint, ++i;
        } else {
            ++disjoint, ++j;
        }
    }
    excess = static_cast<int>((ca.size() - i) + (cb.size() - j));
    const size_t larger = std::max(ca.size(), cb.size());
    const double n = larger < static_cast<size_t>(s.small_genome) ? 1.0 : static_cast<double>(larger);
    const double w = matching > 0 ? weight_diff / matching : 0.0;
    double delta = s.c1 * excess / n + s.c2 * disjoint / n + s.c3 * w;
    if (a.hidden_activation != b.hidden_activation) delta += s.activation_term;
    return delta;
}

void speciate(std::span<const neat::Genome> genomes, SpeciationState& state,
              const CompatibilitySettings& settings, uint64_t generation, Rng& rng) {
    for (auto& sp : state.species) sp.members.clear();
    for (size_t g = 0; g < genomes.size(); ++g) {
        Species* home = nullptr;
        for (auto& sp : state.species) {
            if (compatibility_distance(genomes[g], sp.representative, settings) < state.threshold) {
                home = &sp;
                break;
            }
        }
        if (!home) {
            Species sp;
            sp.id = state.next_species_id++;
            sp.representative = genomes[g];
            sp.last_improved = generation;
            sp.created = generation;
            state.species.push_back(std::move(sp));
            home = &state.species.back();
        }
        home->members.push_back(static_cast<int>(g));
    }
    std::erase_if(state.species, [](const Species& sp) { return sp.members.empty(); });
    for (auto& sp : state.species)
        sp.representative = genomes[sp.members[rng.below(sp.members.size())]];
}

void adjust_threshold(SpeciationState& state, int target_species, double step, double min_threshold) {
    const int count = static_cast<int>(state.species.size());
    if (count < target_species) state.threshold -= step;
    if (count > target_species) state.threshold += step;
    state.threshold = std::max(state.threshold, min_threshold);
}

}  // namespace neatfx::search
