// A genome compiled into a flat program: what every fast evaluator runs. Pruned, ordered by depth,
// flat edge arrays grouped by target and summed in a canonical order; recurrent edges read the
// previous activation. Semantics and the comparison with SharpNEAT and neat-python:
// docs/architecture.md ("The compiled program").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "neat/genome.h"

namespace neatfx::net {

/// One computed (hidden or output) node of a program.
struct ProgramNode {
    neat::NodeId node_id = 0;     ///< the genome's identity of the node
    uint32_t index = 0;           ///< dense value index this node writes
    neat::Activation activation = neat::Activation::Tanh;
    uint32_t first_edge = 0;      ///< first of its incoming edges in the edge arrays
    uint32_t num_edges = 0;       ///< count of its incoming edges (0 for a source-less output)
    uint32_t depth = 1;           ///< layer: 1 + depth of its deepest non-recurrent source
};

/// Input and output names, in genome input and output order (the bias is not an input column).
struct IoNames {
    std::vector<std::string> inputs;
    std::vector<std::string> outputs;
};

struct Program {
    uint32_t num_inputs = 0;       ///< input columns, bias excluded
    bool has_bias = false;         ///< the evaluators supply the bias value 1.0
    uint32_t num_outputs = 0;
    uint32_t num_state_slots = 0;  ///< per-particle floats kept between activations
    uint32_t num_values = 0;       ///< length of the dense value array

    std::vector<ProgramNode> nodes;   ///< computed nodes in evaluation order
    std::vector<uint32_t> edge_source;  ///< dense source index per edge (a state slot if recurrent)
    std::vector<uint32_t> edge_target;  ///< dense target index per edge
    std::vector<float> edge_weight;     ///< weight per edge
    std::vector<uint32_t> output_index;  ///< dense index of each output, genome output order
    std::vector<uint32_t> state_source;  ///< state slot k <- dense index of this node's value

    std::vector<neat::NodeId> value_node_id;  ///< node id behind each dense index (for a state
                                              ///< slot: the node whose previous value it holds)
    std::vector<std::string> input_names;   ///< num_inputs names ("in0".. unless set)
    std::vector<std::string> output_names;  ///< num_outputs names ("out0".. unless set)
    uint32_t pruned_nodes = 0;        ///< hidden nodes dropped by compile
    uint32_t pruned_connections = 0;  ///< enabled connections dropped with them

    uint32_t bias_index() const { return num_inputs; }  ///< valid when has_bias
    uint32_t state_begin() const { return num_inputs + (has_bias ? 1u : 0u); }
    uint32_t computed_begin() const { return state_begin() + num_state_slots; }
    uint32_t num_edges() const { return static_cast<uint32_t>(edge_source.size()); }
    /// True if edge e reads a previous-activation value.
    bool edge_is_recurrent(uint32_t e) const {
        return edge_source[e] >= state_begin() && edge_source[e] < computed_begin();
    }
};

/// Compiles the genome (see the file comment). Throws std::invalid_argument if check_genome
/// (with cycles allowed) rejects it.
Program compile(const neat::Genome& genome);

/// Compiles and names the inputs and outputs; names must match the genome's input/output counts.
Program compile(const neat::Genome& genome, const IoNames& names);

/// Replaces the names; throws std::invalid_argument on a count mismatch.
void set_names(Program& program, IoNames names);

/// "in0".."in{n-1}" and "out0".."out{m-1}".
IoNames default_names(uint32_t num_inputs, uint32_t num_outputs);

/// The generic particle class (paper III-B): Px Py Pz Dc -> Vx Vy Vz R G B (bias implied).
IoNames generic_names();

/// Per genome.nodes index: kept by compile's pruning (inputs, bias and outputs always are).
std::vector<bool> live_nodes(const neat::Genome& genome);

}  // namespace neatfx::net
