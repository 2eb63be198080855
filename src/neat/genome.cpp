#include "neat/genome.h"

#include "neat/markings.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace neatfx::neat {

namespace {

/// Position of a kind in the node order: inputs, bias, outputs, hidden.
int kind_rank(NodeKind k) {
    switch (k) {
        case NodeKind::Input: return 0;
        case NodeKind::Bias: return 1;
        case NodeKind::Output: return 2;
        case NodeKind::Hidden: return 3;
    }
    return 3;
}

}  // namespace

int Genome::node_index(NodeId id) const {
    // Genomes hold tens of nodes: a linear scan beats a map, and the order is not by id.
    for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].id == id) return static_cast<int>(i);
    return -1;
}

int Genome::connection_index(Innovation innovation) const {
    auto it = std::lower_bound(connections.begin(), connections.end(), innovation,
                               [](const ConnectionGene& c, Innovation v) { return c.innovation < v; });
    return (it != connections.end() && it->innovation == innovation)
               ? static_cast<int>(it - connections.begin())
               : -1;
}

bool Genome::has_connection(NodeId in, NodeId out) const {
    return std::any_of(connections.begin(), connections.end(),
                       [&](const ConnectionGene& c) { return c.in == in && c.out == out; });
}

int Genome::count(NodeKind kind) const {
    return static_cast<int>(std::count_if(nodes.begin(), nodes.end(),
                                          [&](const NodeGene& n) { return n.kind == kind; }));
}

int Genome::num_enabled_connections() const {
    return static_cast<int>(std::count_if(connections.begin(), connections.end(),
                                          [](const ConnectionGene& c) { return c.enabled; }));
}

Activation Genome::activation_of(const NodeGene& node) const {
    if (node.kind == NodeKind::Output) return output_activation;
    if (node.kind == NodeKind::Hidden) return per_node_activation ? node.activation : hidden_activation;
    return Activation::Identity;
}

void Genome::add_node(const NodeGene& node) {
    const int rank = kind_rank(node.kind);
    auto it = std::find_if(nodes.begin(), nodes.end(), [&](const NodeGene& n) {
        const int r = kind_rank(n.kind);
        return r > rank || (rank == 3 && r == 3 && n.id > node.id);
    });
    nodes.insert(it, node);
}

void Genome::add_connection(const ConnectionGene& gene) {
    auto it = std::lower_bound(connections.begin(), connections.end(), gene.innovation,
                               [](const ConnectionGene& c, Innovation v) { return c.innovation < v; });
    connections.insert(it, gene);
}

MinimalLayout MinimalLayout::named(std::span<const std::string> in,
                                   std::span<const std::string> out, bool bias) {
    MinimalLayout l;
    for (const auto& n : in) l.inputs.push_back(io_node_id(NodeKind::Input, n));
    for (const auto& n : out) l.outputs.push_back(io_node_id(NodeKind::Output, n));
    l.bias = bias;
    return l;
}

Genome minimal_genome(const MinimalLayout& layout, Activation hidden, Activation output,
                      double weight_range, Rng& rng) {
    Genome g;
    g.hidden_activation = hidden;
    g.output_activation = output;
    std::vector<NodeId> sources = layout.inputs;
    for (NodeId id : layout.inputs) g.nodes.push_back({id, NodeKind::Input, hidden});
    if (layout.bias) {
        const NodeId bias = io_node_id(NodeKind::Bias, "bias");
        g.nodes.push_back({bias, NodeKind::Bias, hidden});
        sources.push_back(bias);
    }
    for (NodeId id : layout.outputs) g.nodes.push_back({id, NodeKind::Output, output});
    // Weights in source-major order (the order of the rng draws is part of the format).
    for (NodeId s : sources)
        for (NodeId o : layout.outputs)
            g.connections.push_back({connection_innovation(s, o), s, o,
                                     rng.uniform(-weight_range, weight_range), true});
    std::sort(g.connections.begin(), g.connections.end(),
              [](const ConnectionGene& a, const ConnectionGene& b) { return a.innovation < b.innovation; });
    return g;
}

namespace {

// Adjacency over all connection genes, keyed by node id.
std::unordered_map<NodeId, std::vector<NodeId>> successors(const Genome& genome) {
    std::unordered_map<NodeId, std::vector<NodeId>> adj;
    for (const auto& c : genome.connections) adj[c.out];  // make sure sinks exist
    for (const auto& c : genome.connections) adj[c.in].push_back(c.out);
    return adj;
}

}  // namespace

bool creates_cycle(const Genome& genome, NodeId in, NodeId out) {
    if (in == out) return true;
    // A cycle appears iff `in` is reachable from `out`.
    const auto adj = successors(genome);
    std::vector<NodeId> stack{out};
    std::unordered_set<NodeId> seen{out};
    while (!stack.empty()) {
        const NodeId n = stack.back();
        stack.pop_back();
        auto it = adj.find(n);
        if (it == adj.end()) continue;
        for (NodeId next : it->second) {
            if (next == in) return true;
            if (seen.insert(next).second) stack.push_back(next);
        }
    }
    return false;
}

bool has_cycle(const Genome& genome) {
    const auto adj = successors(genome);
    // Iterative three-colour depth-first search.
    std::unordered_map<NodeId, uint8_t> colour;  // 0 white, 1 on stack, 2 done
    for (const auto& [start, _] : adj) {
        if (colour[start] != 0) continue;
        std::vector<std::pair<NodeId, size_t>> stack{{start, 0}};
        colour[start] = 1;
        while (!stack.empty()) {
            auto& [node, next_edge] = stack.back();
            const auto& edges = adj.at(node);
            if (next_edge == edges.size()) {
                colour[node] = 2;
                stack.pop_back();
                continue;
            }
            const NodeId to = edges[next_edge++];
            const uint8_t c = colour[to];
            if (c == 1) return true;
            if (c == 0) {
                colour[to] = 1;
                stack.push_back({to, 0});
            }
        }
    }
    return false;
}

std::string check_genome(const Genome& genome, bool feed_forward) {
    std::unordered_set<NodeId> ids;
    for (size_t i = 0; i < genome.nodes.size(); ++i) {
        const NodeGene& n = genome.nodes[i];
        if (!ids.insert(n.id).second) return "node " + std::to_string(i) + ": duplicate id";
        if (i == 0) continue;
        const NodeGene& p = genome.nodes[i - 1];
        if (kind_rank(p.kind) > kind_rank(n.kind) ||
            (n.kind == NodeKind::Hidden && p.kind == NodeKind::Hidden && p.id >= n.id))
            return "node " + std::to_string(i) +
                   ": out of order (inputs, bias, outputs, then hidden nodes by id)";
    }
    for (size_t i = 1; i < genome.connections.size(); ++i)
        if (genome.connections[i - 1].innovation >= genome.connections[i].innovation)
            return "innovations not strictly increasing at connection " + std::to_string(i);
    std::set<std::pair<NodeId, NodeId>> pairs;
    for (size_t i = 0; i < genome.connections.size(); ++i) {
        const auto& c = genome.connections[i];
        const std::string where = "connection " + std::to_string(i) + " (innovation " +
                                  std::to_string(c.innovation) + ")";
        const int in = genome.node_index(c.in);
        const int out = genome.node_index(c.out);
        if (in < 0) return where + ": source node " + std::to_string(c.in) + " does not exist";
        if (out < 0) return where + ": target node " + std::to_string(c.out) + " does not exist";
        const NodeKind out_kind = genome.nodes[out].kind;
        if (out_kind == NodeKind::Input || out_kind == NodeKind::Bias)
            return where + ": feeds an input or bias node";
        if (!std::isfinite(c.weight)) return where + ": weight is not a finite number";
        if (!pairs.insert({c.in, c.out}).second)
            return where + ": duplicates another connection between the same nodes";
    }
    if (feed_forward && has_cycle(genome)) return "connections form a cycle in a feed-forward genome";
    return {};
}

uint64_t genome_hash(const Genome& genome) {
    uint64_t h = 1469598103934665603ull;
    auto mix = [&](const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    };
    auto mix_u64 = [&](uint64_t v) { mix(&v, sizeof v); };
    mix_u64(static_cast<uint64_t>(genome.hidden_activation));
    mix_u64(static_cast<uint64_t>(genome.output_activation));
    mix_u64(genome.per_node_activation);
    for (const auto& n : genome.nodes) {
        mix_u64(n.id);
        mix_u64(static_cast<uint64_t>(n.kind));
        mix_u64(static_cast<uint64_t>(n.activation));
    }
    for (const auto& c : genome.connections) {
        mix_u64(c.innovation);
        mix_u64(c.in);
        mix_u64(c.out);
        uint64_t bits;
        std::memcpy(&bits, &c.weight, sizeof bits);
        mix_u64(bits);
        mix_u64(c.enabled);
    }
    return h;
}

}  // namespace neatfx::neat
