#include "neat/innovation.h"

#include <algorithm>

namespace neatfx::neat {

InnovationHistory InnovationHistory::for_layout(const MinimalLayout& layout) {
    InnovationHistory h;
    h.next_node_id = static_cast<NodeId>(layout.num_nodes());
    h.next_innovation = static_cast<Innovation>(layout.num_connections());
    return h;
}

Innovation InnovationHistory::connection(NodeId in, NodeId out) {
    auto [it, inserted] = connections.try_emplace({in, out}, next_innovation);
    if (inserted) ++next_innovation;
    return it->second;
}

SplitMarking InnovationHistory::split(const Genome& genome, Innovation split) {
    auto it = splits.find(split);
    if (it != splits.end() && genome.node_index(it->second.node) < 0) return it->second;
    SplitMarking m{next_node_id++, next_innovation, next_innovation + 1};
    next_innovation += 2;
    if (it == splits.end()) splits.emplace(split, m);
    return m;
}

void InnovationHistory::new_generation() {
    connections.clear();
    splits.clear();
    ++generation;
}

void InnovationHistory::reserve_above(const Genome& genome) {
    for (const auto& n : genome.nodes) next_node_id = std::max(next_node_id, n.id + 1);
    for (const auto& c : genome.connections)
        next_innovation = std::max(next_innovation, c.innovation + 1);
}

}  // namespace neatfx::neat
