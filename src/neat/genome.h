// NEAT genome: node genes and connection genes with historical markings.
//
// Stanley and Miikkulainen, "Evolving Neural Networks through Augmenting Topologies",
// Evolutionary Computation 10(2), 2002, section 3.1. Node ids and innovation numbers are
// identities shared across a population, never indices into these vectors.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "neat/activation.h"
#include "neat/random.h"

namespace neatfx::neat {

using NodeId = uint32_t;      ///< identity of a node gene, shared across genomes; not an index
using Innovation = uint32_t;  ///< historical marking of a connection gene; not an index

enum class NodeKind : uint8_t { Input, Bias, Output, Hidden };

struct NodeGene {
    NodeId id = 0;
    NodeKind kind = NodeKind::Hidden;
    /// Used for hidden nodes only when per-node activation is on; otherwise the genome's.
    Activation activation = Activation::Tanh;

    friend bool operator==(const NodeGene&, const NodeGene&) = default;
};

struct ConnectionGene {
    Innovation innovation = 0;
    NodeId in = 0;
    NodeId out = 0;
    double weight = 0.0;
    bool enabled = true;

    friend bool operator==(const ConnectionGene&, const ConnectionGene&) = default;
};

struct Genome {
    std::vector<NodeGene> nodes;              ///< sorted by id; inputs, bias, outputs come first
    std::vector<ConnectionGene> connections;  ///< sorted by innovation
    Activation hidden_activation = Activation::Tanh;  ///< shared by all hidden nodes (paper III-B)
    Activation output_activation = Activation::Tanh;  ///< applied at output nodes
    bool per_node_activation = false;  ///< CPPN-style option: hidden nodes use their own function

    /// Index into `nodes` of the node with this id, or -1.
    int node_index(NodeId id) const;
    /// Index into `connections` of the gene with this innovation, or -1.
    int connection_index(Innovation innovation) const;
    /// True if some connection gene (enabled or not) already links in -> out.
    bool has_connection(NodeId in, NodeId out) const;

    int count(NodeKind kind) const;
    int num_inputs() const { return count(NodeKind::Input); }
    int num_outputs() const { return count(NodeKind::Output); }
    int num_hidden() const { return count(NodeKind::Hidden); }
    int num_enabled_connections() const;

    /// The activation a node applies: its own when per-node is on, else the genome's.
    Activation activation_of(const NodeGene& node) const;

    /// Inserts keeping the sort orders.
    void add_node(const NodeGene& node);
    void add_connection(const ConnectionGene& gene);

    /// Gene for gene, in order (weights compared as doubles).
    friend bool operator==(const Genome&, const Genome&) = default;
};

/// Ids of the minimal genome's nodes: inputs 0..n_in-1, bias n_in (if any), then the outputs.
/// The minimal connections use the fixed innovations in*n_out + out_offset, so every minimal
/// genome of a layout aligns with every other, whenever it was made.
struct MinimalLayout {
    int num_inputs = 0;   ///< without the bias
    int num_outputs = 0;
    bool bias = true;

    int num_nodes() const { return num_inputs + (bias ? 1 : 0) + num_outputs; }
    int num_connections() const { return (num_inputs + (bias ? 1 : 0)) * num_outputs; }
};

/// Inputs (and bias) fully connected to the outputs, no hidden nodes; weights uniform in
/// [-weight_range, weight_range] from `rng`.
Genome minimal_genome(const MinimalLayout& layout, Activation hidden, Activation output,
                      double weight_range, Rng& rng);

/// True if adding in -> out to the genome would close a directed cycle (disabled genes count,
/// since a toggle can re-enable them). A self-loop (in == out) is a cycle.
bool creates_cycle(const Genome& genome, NodeId in, NodeId out);

/// True if the connection genes (enabled or not) contain a directed cycle.
bool has_cycle(const Genome& genome);

/// Checks the structural invariants (sorted unique ids and innovations, endpoints exist,
/// nothing feeds an input or bias, finite weights, no duplicate in->out, and no cycle when
/// `feed_forward`). Returns an empty string when valid, else what is wrong.
std::string check_genome(const Genome& genome, bool feed_forward);

/// 64-bit FNV-1a over every gene field: equal genomes hash equal (used by determinism tests).
uint64_t genome_hash(const Genome& genome);

}  // namespace neatfx::neat
