// Content-derived markings (neat/markings.h): splitmix64's bijective finaliser chained over
// domain-tagged words.
#include "neat/markings.h"

#include <algorithm>

namespace neatfx::neat {

namespace {

/// splitmix64's finaliser: a bijection on 64-bit words with full avalanche.
constexpr uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Domain tags keep the id spaces apart (a node id is never an innovation's hash by design).
enum : uint64_t { kTagInput = 1, kTagBias, kTagOutput, kTagConnection, kTagSplit, kTagLegacy };

/// For a fixed tag and `a`, distinct `b` give distinct results (mix is a bijection).
constexpr uint64_t combine(uint64_t tag, uint64_t a, uint64_t b) {
    return mix(mix(mix(tag) ^ a) ^ b);
}

}  // namespace

uint64_t text_hash(std::string_view text) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (const unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
    return mix(h);
}

NodeId io_node_id(NodeKind kind, std::string_view name) {
    const uint64_t tag = kind == NodeKind::Input ? kTagInput
                         : kind == NodeKind::Bias ? kTagBias
                                                  : kTagOutput;
    return combine(tag, text_hash(name), 0);
}

Innovation connection_innovation(NodeId in, NodeId out) { return combine(kTagConnection, in, out); }

NodeId split_node_id(Innovation split, uint32_t k) { return combine(kTagSplit, split, k); }

NodeId next_split_node_id(const Genome& genome, Innovation split) {
    for (uint32_t k = 0;; ++k) {
        const NodeId id = split_node_id(split, k);
        if (genome.node_index(id) < 0) return id;
    }
}

NodeId legacy_node_id(uint64_t salt, uint64_t old_id) { return combine(kTagLegacy, salt, old_id); }

void remark_connections(Genome& genome) {
    for (auto& c : genome.connections) c.innovation = connection_innovation(c.in, c.out);
    std::sort(genome.connections.begin(), genome.connections.end(),
              [](const ConnectionGene& a, const ConnectionGene& b) { return a.innovation < b.innovation; });
    std::vector<NodeGene> nodes;
    nodes.swap(genome.nodes);
    for (const auto& n : nodes) genome.add_node(n);
}

}  // namespace neatfx::neat
