#include "neat/mutation.h"

#include <algorithm>
#include <span>

namespace neatfx::neat {

namespace {

std::span<const Activation> allowed(const MutationSettings& settings) {
    if (settings.allowed_activations.empty()) return kPaperActivations;
    return settings.allowed_activations;
}

// A different function from the allowed set, or `current` if there is no other.
Activation pick_other(std::span<const Activation> set, Activation current, Rng& rng) {
    std::vector<Activation> others;
    for (Activation a : set)
        if (a != current) others.push_back(a);
    if (others.empty()) return current;
    return others[rng.below(others.size())];
}

}  // namespace

void mutate_weights(Genome& genome, const MutationSettings& settings, Rng& rng) {
    for (auto& c : genome.connections) {
        if (rng.chance(settings.weight_perturb_prob))
            c.weight += rng.normal() * settings.weight_perturb_power;
        else
            c.weight = rng.uniform(-settings.weight_replace_range, settings.weight_replace_range);
        c.weight = std::clamp(c.weight, -settings.weight_limit, settings.weight_limit);
    }
}

bool mutate_add_connection(Genome& genome, const MutationSettings& settings, Rng& rng) {
    const size_t n = genome.nodes.size();
    if (n == 0) return false;
    for (int attempt = 0; attempt < settings.add_connection_tries; ++attempt) {
        const NodeGene& from = genome.nodes[rng.below(n)];
        const NodeGene& to = genome.nodes[rng.below(n)];
        if (to.kind == NodeKind::Input || to.kind == NodeKind::Bias) continue;
        if (settings.feed_forward && from.kind == NodeKind::Output) continue;
        if (genome.has_connection(from.id, to.id)) continue;
        if (settings.feed_forward && creates_cycle(genome, from.id, to.id)) continue;
        const double w = rng.uniform(-settings.weight_replace_range, settings.weight_replace_range);
        genome.add_connection({connection_innovation(from.id, to.id), from.id, to.id, w, true});
        return true;
    }
    return false;
}

bool mutate_add_node(Genome& genome, Rng& rng) {
    std::vector<size_t> enabled;
    for (size_t i = 0; i < genome.connections.size(); ++i)
        if (genome.connections[i].enabled) enabled.push_back(i);
    if (enabled.empty()) return false;
    const ConnectionGene old = genome.connections[enabled[rng.below(enabled.size())]];
    const NodeId node = next_split_node_id(genome, old.innovation);
    genome.connections[genome.connection_index(old.innovation)].enabled = false;
    genome.add_node({node, NodeKind::Hidden, genome.hidden_activation});
    genome.add_connection({connection_innovation(old.in, node), old.in, node, 1.0, true});
    genome.add_connection({connection_innovation(node, old.out), node, old.out, old.weight, true});
    return true;
}

bool mutate_toggle_enable(Genome& genome, const MutationSettings& settings, Rng& rng) {
    if (genome.connections.empty()) return false;
    ConnectionGene& c = genome.connections[rng.below(genome.connections.size())];
    // Disabled genes are never removed, so the cycle check in creates_cycle already counted
    // them: re-enabling one cannot close a cycle in a feed-forward genome.
    (void)settings;
    c.enabled = !c.enabled;
    return true;
}

bool mutate_activation(Genome& genome, const MutationSettings& settings, Rng& rng) {
    const Activation next = pick_other(allowed(settings), genome.hidden_activation, rng);
    if (next == genome.hidden_activation) return false;
    genome.hidden_activation = next;
    return true;
}

bool mutate_output_activation(Genome& genome, const MutationSettings& settings, Rng& rng) {
    const Activation next = pick_other(allowed(settings), genome.output_activation, rng);
    if (next == genome.output_activation) return false;
    genome.output_activation = next;
    for (auto& n : genome.nodes)
        if (n.kind == NodeKind::Output) n.activation = next;
    return true;
}

bool mutate_node_activation(Genome& genome, const MutationSettings& settings, Rng& rng) {
    std::vector<size_t> hidden;
    for (size_t i = 0; i < genome.nodes.size(); ++i)
        if (genome.nodes[i].kind == NodeKind::Hidden) hidden.push_back(i);
    if (hidden.empty()) return false;
    NodeGene& node = genome.nodes[hidden[rng.below(hidden.size())]];
    const Activation next = pick_other(allowed(settings), node.activation, rng);
    if (next == node.activation) return false;
    node.activation = next;
    return true;
}

bool mutate(Genome& genome, const MutationSettings& settings, Rng& rng) {
    bool structural = false;
    // As in the 2002 paper, a structural mutation and a weight mutation are alternatives:
    // an offspring that grew a node keeps its weights, so the new structure is tested as is.
    if (rng.chance(settings.add_node_prob)) {
        structural = mutate_add_node(genome, rng);
    } else if (rng.chance(settings.add_connection_prob)) {
        structural = mutate_add_connection(genome, settings, rng);
    } else {
        if (rng.chance(settings.weight_mutate_prob)) mutate_weights(genome, settings, rng);
        if (rng.chance(settings.toggle_enable_prob)) mutate_toggle_enable(genome, settings, rng);
    }
    if (rng.chance(settings.activation_change_prob)) mutate_activation(genome, settings, rng);
    // Drawn only when on, so settings without it (XOR's) keep their random sequence.
    if (settings.output_activation_prob > 0.0 && rng.chance(settings.output_activation_prob))
        mutate_output_activation(genome, settings, rng);
    if (genome.per_node_activation && rng.chance(settings.node_activation_prob))
        mutate_node_activation(genome, settings, rng);
    return structural;
}

}  // namespace neatfx::neat
