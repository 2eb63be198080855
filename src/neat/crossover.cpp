#include "neat/crossover.h"

#include <algorithm>

namespace neatfx::neat {

namespace {

// False if `gene` duplicates an in->out pair the child has, or (feed-forward) closes a cycle:
// two acyclic parents can together hold a cycle, and two genes can link the same pair.
bool can_inherit(const Genome& child, const ConnectionGene& gene, const CrossoverSettings& settings) {
    if (child.has_connection(gene.in, gene.out)) return false;
    return !(settings.feed_forward && creates_cycle(child, gene.in, gene.out));
}

void inherit_node(Genome& child, const Genome& a, const Genome& b, NodeId id, Rng& rng) {
    if (child.node_index(id) >= 0) return;
    const int ia = a.node_index(id), ib = b.node_index(id);
    const NodeGene* node = nullptr;
    if (ia >= 0 && ib >= 0)
        node = rng.chance(0.5) ? &a.nodes[ia] : &b.nodes[ib];
    else
        node = ia >= 0 ? &a.nodes[ia] : &b.nodes[ib];
    child.add_node(*node);
}

}  // namespace

Genome crossover(const Genome& a, double fitness_a, const Genome& b, double fitness_b,
                 const CrossoverSettings& settings, Rng& rng) {
    const bool equal = fitness_a == fitness_b;
    const bool a_fitter = fitness_a > fitness_b;
    Genome child;
    child.per_node_activation = a.per_node_activation || b.per_node_activation;
    const Genome& fitter = (a_fitter || equal) ? a : b;
    child.output_activation = fitter.output_activation;
    child.hidden_activation = equal ? (rng.chance(0.5) ? a : b).hidden_activation
                                    : fitter.hidden_activation;
    // Input, bias and output nodes always come through.
    for (const Genome* g : {&a, &b})
        for (const auto& n : g->nodes)
            if (n.kind != NodeKind::Hidden && child.node_index(n.id) < 0) child.add_node(n);

    auto keep_disabled = [&](bool disabled_somewhere) {
        return disabled_somewhere && rng.chance(settings.disable_prob);
    };
    size_t i = 0, j = 0;
    while (i < a.connections.size() || j < b.connections.size()) {
        const ConnectionGene* ga = i < a.connections.size() ? &a.connections[i] : nullptr;
        const ConnectionGene* gb = j < b.connections.size() ? &b.connections[j] : nullptr;
        ConnectionGene gene;
        bool take = false, matched = false;
        if (ga && gb && ga->innovation == gb->innovation &&
            (ga->in != gb->in || ga->out != gb->out)) {
            // Two structures under one marking (a 64-bit hash collision, neat/markings.h): never
            // aligned; a's gene is offered alone, b's dropped, so the child's markings stay unique.
            gene = *ga;
            take = true;
            ++i, ++j;
        } else if (ga && gb && ga->innovation == gb->innovation) {  // matching
            gene = rng.chance(0.5) ? *ga : *gb;
            gene.enabled = !keep_disabled(!ga->enabled || !gb->enabled);
            take = matched = true;
            ++i, ++j;
        } else if (ga && (!gb || ga->innovation < gb->innovation)) {  // disjoint/excess of a
            gene = *ga;
            take = a_fitter || equal;
            ++i;
        } else {  // disjoint/excess of b
            gene = *gb;
            take = !a_fitter || equal;
            ++j;
        }
        if (!take) continue;
        if (!gene.enabled && !matched)
            gene.enabled = !keep_disabled(true);
        if (!can_inherit(child, gene, settings)) continue;
        inherit_node(child, a, b, gene.in, rng);
        inherit_node(child, a, b, gene.out, rng);
        child.connections.push_back(gene);  // genes arrive in innovation order
    }
    return child;
}

Genome crossover_many(std::span<const Genome* const> parents, const CrossoverSettings& settings,
                      Rng& rng) {
    Genome child = *parents.front();
    for (size_t k = 1; k < parents.size(); ++k)
        child = crossover(child, 0.0, *parents[k], 0.0, settings, rng);
    return child;
}

}  // namespace neatfx::neat
