// NEAT genome: node genes and connection genes with historical markings (Stanley and
// Miikkulainen, "Evolving Neural Networks through Augmenting Topologies", 2002, section 3.1).
// Node ids and innovations are identities (neat/markings.h), never indices into these vectors.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "neat/activation.h"
#include "neat/random.h"

namespace neatfx::neat {

using NodeId = uint64_t;      ///< identity of a node gene, the same in every genome; not an index
using Innovation = uint64_t;  ///< marking of a connection gene: a function of its endpoints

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
    /// Inputs (in column order), the bias, outputs (in column order), then hidden nodes by id.
    std::vector<NodeGene> nodes;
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

    /// Inserts keeping the orders: an input, bias or output after the others of its kind, a hidden
    /// node by id.
    void add_node(const NodeGene& node);
    void add_connection(const ConnectionGene& gene);

    /// Gene for gene, in order (weights compared as doubles).
    friend bool operator==(const Genome&, const Genome&) = default;
};

/// What a minimal genome connects: input and output node ids in column order, and a bias.
struct MinimalLayout {
    std::vector<NodeId> inputs;   ///< without the bias
    std::vector<NodeId> outputs;
    bool bias = true;

    /// Ids from names (neat::io_node_id): the same names give the same nodes in every genome.
    static MinimalLayout named(std::span<const std::string> inputs,
                               std::span<const std::string> outputs, bool bias = true);
    int num_inputs() const { return static_cast<int>(inputs.size()); }
    int num_outputs() const { return static_cast<int>(outputs.size()); }
};

/// Inputs (and bias) fully connected to the outputs, no hidden nodes; weights uniform in
/// [-weight_range, weight_range] from `rng`. Markings come from the node ids, so every minimal
/// genome of a layout aligns with every other, whenever it was made.
Genome minimal_genome(const MinimalLayout& layout, Activation hidden, Activation output,
                      double weight_range, Rng& rng);

/// True if adding in -> out to the genome would close a directed cycle (disabled genes count,
/// since a toggle can re-enable them). A self-loop (in == out) is a cycle.
bool creates_cycle(const Genome& genome, NodeId in, NodeId out);

/// True if the connection genes (enabled or not) contain a directed cycle.
bool has_cycle(const Genome& genome);

/// Checks the structural invariants (the node order above, unique ids, sorted unique
/// innovations, endpoints exist, nothing feeds an input or bias, finite weights, no duplicate
/// in->out, and no cycle when `feed_forward`). Returns an empty string when valid, else what is
/// wrong.
std::string check_genome(const Genome& genome, bool feed_forward);

/// 64-bit FNV-1a over every gene field: equal genomes hash equal (used by determinism tests).
uint64_t genome_hash(const Genome& genome);

}  // namespace neatfx::neat
