// Genome -> Program compilation: pruning, recurrent-edge classification (DFS back edges), depth
// ordering (SharpNEAT-style acyclic depth analysis), dense indices and flat edge arrays.
// See net/program.h for the semantics.
#include "net/program.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace neatfx::net {

namespace {

using neat::NodeKind;

bool is_source_kind(NodeKind k) { return k == NodeKind::Input || k == NodeKind::Bias; }

/// Enabled connections as adjacency lists of connection indices (innovation order kept).
struct Adjacency {
    std::vector<std::vector<uint32_t>> out;  ///< per node index: outgoing connection indices
    std::vector<std::vector<uint32_t>> in;   ///< per node index: incoming connection indices
    std::vector<uint32_t> from, to;          ///< per connection index: node indices (or ~0u)
};

Adjacency enabled_adjacency(const neat::Genome& g, const std::vector<bool>* keep) {
    Adjacency a;
    a.out.resize(g.nodes.size());
    a.in.resize(g.nodes.size());
    a.from.assign(g.connections.size(), ~0u);
    a.to.assign(g.connections.size(), ~0u);
    for (uint32_t c = 0; c < g.connections.size(); ++c) {
        const auto& gene = g.connections[c];
        if (!gene.enabled) continue;
        const int u = g.node_index(gene.in), v = g.node_index(gene.out);
        if (u < 0 || v < 0) continue;
        if (keep && (!(*keep)[u] || !(*keep)[v])) continue;
        a.from[c] = static_cast<uint32_t>(u);
        a.to[c] = static_cast<uint32_t>(v);
        a.out[u].push_back(c);
        a.in[v].push_back(c);
    }
    return a;
}

/// Marks every node reachable from `seeds` following `edges` (out: forward, in: backward).
std::vector<bool> reach(const Adjacency& a, const std::vector<uint32_t>& seeds, bool forward) {
    std::vector<bool> seen(a.out.size(), false);
    std::vector<uint32_t> stack(seeds);
    for (uint32_t s : seeds) seen[s] = true;
    while (!stack.empty()) {
        const uint32_t u = stack.back();
        stack.pop_back();
        for (uint32_t c : forward ? a.out[u] : a.in[u]) {
            const uint32_t v = forward ? a.to[c] : a.from[c];
            if (!seen[v]) {
                seen[v] = true;
                stack.push_back(v);
            }
        }
    }
    return seen;
}

/// Back edges of an iterative DFS from `roots` (in order), then from any unvisited node in index
/// order; outgoing connections in innovation order. Returns per connection index: recurrent?
std::vector<bool> back_edges(const Adjacency& a, const std::vector<uint32_t>& roots,
                             const std::vector<bool>& live) {
    enum : uint8_t { White, Gray, Black };
    std::vector<uint8_t> color(a.out.size(), White);
    std::vector<bool> recurrent(a.from.size(), false);
    std::vector<std::pair<uint32_t, size_t>> stack;  // (node, next outgoing position)
    auto visit = [&](uint32_t root) {
        if (color[root] != White) return;
        color[root] = Gray;
        stack.push_back({root, 0});
        while (!stack.empty()) {
            auto& [u, pos] = stack.back();
            if (pos == a.out[u].size()) {
                color[u] = Black;
                stack.pop_back();
                continue;
            }
            const uint32_t c = a.out[u][pos++];
            const uint32_t v = a.to[c];
            if (color[v] == Gray) {
                recurrent[c] = true;
            } else if (color[v] == White) {
                color[v] = Gray;
                stack.push_back({v, 0});  // may invalidate u/pos: not used after this
            }
        }
    };
    for (uint32_t r : roots) visit(r);
    for (uint32_t i = 0; i < a.out.size(); ++i)
        if (live[i]) visit(i);
    return recurrent;
}

}  // namespace

std::vector<bool> live_nodes(const neat::Genome& g) {
    const Adjacency a = enabled_adjacency(g, nullptr);
    std::vector<uint32_t> sources, outputs;
    for (uint32_t i = 0; i < g.nodes.size(); ++i) {
        if (is_source_kind(g.nodes[i].kind)) sources.push_back(i);
        if (g.nodes[i].kind == NodeKind::Output) outputs.push_back(i);
    }
    const std::vector<bool> fwd = reach(a, sources, true);
    const std::vector<bool> bwd = reach(a, outputs, false);
    std::vector<bool> live(g.nodes.size());
    for (uint32_t i = 0; i < g.nodes.size(); ++i)
        live[i] = g.nodes[i].kind != NodeKind::Hidden || (fwd[i] && bwd[i]);
    return live;
}

IoNames default_names(uint32_t num_inputs, uint32_t num_outputs) {
    IoNames names;
    for (uint32_t i = 0; i < num_inputs; ++i) names.inputs.push_back("in" + std::to_string(i));
    for (uint32_t o = 0; o < num_outputs; ++o) names.outputs.push_back("out" + std::to_string(o));
    return names;
}

IoNames generic_names() {
    return {{"Px", "Py", "Pz", "Dc"}, {"Vx", "Vy", "Vz", "R", "G", "B"}};
}

void set_names(Program& program, IoNames names) {
    if (names.inputs.size() != program.num_inputs || names.outputs.size() != program.num_outputs)
        throw std::invalid_argument(
            "net::set_names: " + std::to_string(names.inputs.size()) + " input and " +
            std::to_string(names.outputs.size()) + " output names for a program with " +
            std::to_string(program.num_inputs) + " inputs and " +
            std::to_string(program.num_outputs) + " outputs");
    program.input_names = std::move(names.inputs);
    program.output_names = std::move(names.outputs);
}

Program compile(const neat::Genome& g, const IoNames& names) {
    Program p = compile(g);
    set_names(p, names);
    return p;
}

Program compile(const neat::Genome& g) {
    if (const std::string err = neat::check_genome(g, /*feed_forward=*/false); !err.empty())
        throw std::invalid_argument("net::compile: invalid genome: " + err);
    const uint32_t n = static_cast<uint32_t>(g.nodes.size());
    const std::vector<bool> live = live_nodes(g);
    const Adjacency a = enabled_adjacency(g, &live);

    Program p;
    std::vector<uint32_t> inputs, outputs, roots;
    int bias = -1;
    for (uint32_t i = 0; i < n; ++i) {
        switch (g.nodes[i].kind) {
            case NodeKind::Input: inputs.push_back(i); break;
            case NodeKind::Bias: bias = static_cast<int>(i); break;
            case NodeKind::Output: outputs.push_back(i); break;
            case NodeKind::Hidden: p.pruned_nodes += live[i] ? 0 : 1; break;
        }
    }
    for (const auto& c : g.connections) p.pruned_connections += c.enabled ? 1 : 0;
    for (const auto& in : a.in) p.pruned_connections -= static_cast<uint32_t>(in.size());

    roots = inputs;
    if (bias >= 0) roots.push_back(static_cast<uint32_t>(bias));
    const std::vector<bool> recurrent = back_edges(a, roots, live);

    // Depth over the non-recurrent edges (a DAG), by Kahn's algorithm.
    std::vector<uint32_t> depth(n, 0), indegree(n, 0);
    for (uint32_t c = 0; c < a.from.size(); ++c)
        if (a.from[c] != ~0u && !recurrent[c]) ++indegree[a.to[c]];
    std::vector<uint32_t> ready;
    for (uint32_t i = 0; i < n; ++i) {
        if (!live[i]) continue;
        if (!is_source_kind(g.nodes[i].kind)) depth[i] = 1;
        if (indegree[i] == 0) ready.push_back(i);
    }
    for (size_t head = 0; head < ready.size(); ++head) {
        const uint32_t u = ready[head];
        for (uint32_t c : a.out[u]) {
            if (recurrent[c]) continue;
            const uint32_t v = a.to[c];
            depth[v] = std::max(depth[v], depth[u] + 1);
            if (--indegree[v] == 0) ready.push_back(v);
        }
    }

    // Computed nodes ordered by depth, ties in genome node order (outputs, then hidden by id).
    std::vector<uint32_t> order;
    for (uint32_t i = 0; i < n; ++i)
        if (live[i] && !is_source_kind(g.nodes[i].kind)) order.push_back(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t x, uint32_t y) { return depth[x] < depth[y]; });

    // State slots: sources of recurrent edges, by node id.
    std::vector<bool> needs_state(n, false);
    for (uint32_t c = 0; c < a.from.size(); ++c)
        if (recurrent[c]) needs_state[a.from[c]] = true;

    p.num_inputs = static_cast<uint32_t>(inputs.size());
    p.has_bias = bias >= 0;
    p.num_outputs = static_cast<uint32_t>(outputs.size());
    std::vector<uint32_t> dense(n, ~0u), slot(n, ~0u);
    for (uint32_t i = 0; i < inputs.size(); ++i) {
        dense[inputs[i]] = i;
        p.value_node_id.push_back(g.nodes[inputs[i]].id);
    }
    if (bias >= 0) {
        dense[bias] = p.num_inputs;
        p.value_node_id.push_back(g.nodes[bias].id);
    }
    for (uint32_t i = 0; i < n; ++i) {
        if (!needs_state[i]) continue;
        slot[i] = p.state_begin() + p.num_state_slots++;
        p.value_node_id.push_back(g.nodes[i].id);
    }
    for (uint32_t k = 0; k < order.size(); ++k) {
        dense[order[k]] = p.computed_begin() + k;
        p.value_node_id.push_back(g.nodes[order[k]].id);
    }
    p.num_values = static_cast<uint32_t>(p.value_node_id.size());
    for (uint32_t i = 0; i < n; ++i)
        if (needs_state[i]) p.state_source.push_back(dense[i]);
    for (uint32_t o : outputs) p.output_index.push_back(dense[o]);

    for (uint32_t v : order) {
        ProgramNode node;
        node.node_id = g.nodes[v].id;
        node.index = dense[v];
        node.activation = g.activation_of(g.nodes[v]);
        node.first_edge = p.num_edges();
        node.depth = depth[v];
        // Sources in genome node order (inputs in column order, the bias, outputs, hidden nodes
        // by id): a canonical order, independent of how genes are marked, that the graph walk
        // repeats (net/graph_walk.cpp), so every evaluator sums in the same order.
        std::vector<std::pair<uint32_t, uint32_t>> edges;  // (source node index, connection)
        for (uint32_t c : a.in[v]) edges.push_back({a.from[c], c});
        std::sort(edges.begin(), edges.end());
        for (const auto& [u, c] : edges) {
            p.edge_source.push_back(recurrent[c] ? slot[u] : dense[u]);
            p.edge_target.push_back(dense[v]);
            p.edge_weight.push_back(static_cast<float>(g.connections[c].weight));
        }
        node.num_edges = p.num_edges() - node.first_edge;
        p.nodes.push_back(node);
    }
    IoNames names = default_names(p.num_inputs, p.num_outputs);
    p.input_names = std::move(names.inputs);
    p.output_names = std::move(names.outputs);
    return p;
}

}  // namespace neatfx::net
