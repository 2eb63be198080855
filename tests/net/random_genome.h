// Random genomes for the net/ tests: every activation function, hidden nodes, disabled genes,
// per-node activation, and recurrent connections (self-loops, cycles) unless feed-forward.
#pragma once

#include <cstdint>

#include "neat/genome.h"
#include "neat/random.h"

namespace neatfx::test {

struct RandomGenomeSpec {
    bool feed_forward = false;   ///< no cycles when true
    int max_inputs = 5;          ///< 1..max_inputs inputs (bias optional)
    int max_outputs = 4;
    int max_hidden = 10;
    int max_connections = 40;
    double weight_range = 3.0;   ///< uniform in [-weight_range, weight_range]
};

inline neat::Activation random_activation(Rng& rng) {
    return static_cast<neat::Activation>(rng.below(neat::kActivationCount));
}

inline neat::Genome random_genome(Rng& rng, const RandomGenomeSpec& spec = {}) {
    using neat::NodeKind;
    neat::Genome g;
    g.hidden_activation = random_activation(rng);
    g.output_activation = random_activation(rng);
    g.per_node_activation = rng.chance(0.3);
    const int n_in = 1 + static_cast<int>(rng.below(spec.max_inputs));
    const bool bias = rng.chance(0.7);
    const int n_out = 1 + static_cast<int>(rng.below(spec.max_outputs));
    const int n_hidden = static_cast<int>(rng.below(spec.max_hidden + 1));
    neat::NodeId id = 0;
    for (int i = 0; i < n_in; ++i) g.add_node({id++, NodeKind::Input, neat::Activation::Identity});
    if (bias) g.add_node({id++, NodeKind::Bias, neat::Activation::Identity});
    for (int i = 0; i < n_out; ++i) g.add_node({id++, NodeKind::Output, neat::Activation::Tanh});
    id += static_cast<neat::NodeId>(rng.below(5));  // ids are not indices
    for (int i = 0; i < n_hidden; ++i)
        g.add_node({id++ + static_cast<neat::NodeId>(rng.below(3)) * 100, NodeKind::Hidden,
                    random_activation(rng)});
    const int tries = static_cast<int>(rng.below(spec.max_connections + 1));
    neat::Innovation innovation = static_cast<neat::Innovation>(rng.below(10));
    for (int t = 0; t < tries; ++t) {
        const auto& a = g.nodes[rng.below(g.nodes.size())];
        const auto& b = g.nodes[rng.below(g.nodes.size())];
        if (b.kind == NodeKind::Input || b.kind == NodeKind::Bias) continue;
        if (g.has_connection(a.id, b.id)) continue;
        if (spec.feed_forward && neat::creates_cycle(g, a.id, b.id)) continue;
        neat::ConnectionGene c;
        c.innovation = innovation;
        innovation += 1 + static_cast<neat::Innovation>(rng.below(3));
        c.in = a.id;
        c.out = b.id;
        c.weight = rng.uniform(-spec.weight_range, spec.weight_range);
        c.enabled = rng.chance(0.85);
        g.add_connection(c);
    }
    // NEAT add-node mutations: split enabled connections through new hidden nodes.
    const int splits = static_cast<int>(rng.below(5));
    for (int t = 0; t < splits && !g.connections.empty(); ++t) {
        auto& old = g.connections[rng.below(g.connections.size())];
        if (!old.enabled || old.in == old.out) continue;
        old.enabled = false;
        const neat::ConnectionGene split = old;
        const neat::NodeId h = g.nodes.back().id + 1;
        g.add_node({h, NodeKind::Hidden, random_activation(rng)});
        g.add_connection({innovation++, split.in, h, 1.0, true});
        g.add_connection({innovation++, h, split.out, split.weight, true});
    }
    return g;
}

}  // namespace neatfx::test
