#include "research/graph_walk.h"

#include <algorithm>
#include <unordered_map>

#include "net/activation.h"
#include "net/program.h"

namespace neatfx::net {

GraphWalkNetwork GraphWalkNetwork::build(const neat::Genome& genome) {
    using neat::NodeKind;
    GraphWalkNetwork net;
    std::unordered_map<neat::NodeId, int> index;  // node id -> dense index
    for (const auto& n : genome.nodes) index[n.id] = net.num_values++;
    for (const auto& n : genome.nodes) {
        if (n.kind == NodeKind::Input) net.input_index.push_back(index[n.id]);
        if (n.kind == NodeKind::Bias) net.bias_index = index[n.id];
        if (n.kind == NodeKind::Output) net.output_index.push_back(index[n.id]);
    }
    net.num_inputs = static_cast<int>(net.input_index.size());

    // Kahn's algorithm over the enabled connections between live nodes (net::live_nodes: the
    // same pruning as net::compile, so both give the same values); nodes left on a cycle are
    // dropped with their edges (a feed-forward genome has none).
    const size_t n = genome.nodes.size();
    const std::vector<bool> live = live_nodes(genome);
    std::vector<std::vector<GraphWalkNetwork::Incoming>> incoming(n);
    std::vector<std::vector<int>> outgoing(n);
    std::vector<int> indegree(n, 0);
    for (const auto& c : genome.connections) {
        if (!c.enabled) continue;
        const int from = index.at(c.in), to = index.at(c.out);
        if (!live[from] || !live[to]) continue;
        incoming[to].push_back({from, static_cast<float>(c.weight)});
        outgoing[from].push_back(to);
        ++indegree[to];
    }
    std::vector<int> ready;
    for (size_t i = 0; i < n; ++i)
        if (live[i] && indegree[i] == 0) ready.push_back(static_cast<int>(i));
    for (size_t head = 0; head < ready.size(); ++head) {
        const int i = ready[head];
        const auto& node = genome.nodes[i];
        // Incoming by source in genome node order, as net::compile sums them.
        std::sort(incoming[i].begin(), incoming[i].end(),
                  [](const auto& x, const auto& y) { return x.source < y.source; });
        if (node.kind == NodeKind::Hidden || node.kind == NodeKind::Output)
            net.order.push_back({i, genome.activation_of(node), incoming[i]});
        for (int to : outgoing[i])
            if (--indegree[to] == 0) ready.push_back(to);
    }
    return net;
}

void GraphWalkNetwork::activate(std::span<const float> inputs, std::span<float> outputs,
                                std::span<float> values) const {
    for (auto& v : values) v = 0.0f;
    for (int i = 0; i < num_inputs; ++i) values[input_index[i]] = inputs[i];
    if (bias_index >= 0) values[bias_index] = 1.0f;
    for (const auto& node : order) {
        float sum = 0.0f;
        for (const auto& in : node.incoming) sum += values[in.source] * in.weight;
        values[node.index] = net::activate(node.activation, sum);
    }
    for (size_t o = 0; o < output_index.size(); ++o) outputs[o] = values[output_index[o]];
}

}  // namespace neatfx::net
