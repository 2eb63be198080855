// Per-sample feed-forward activation of a genome, the way NEAT libraries do it: build an
// evaluation order once, then for each sample walk the node list and sum each node's incoming
// connections. Obvious and slow; the XOR experiment uses it, and `neatfx bench net` uses it as
// the anchor that the batched evaluator is measured against.
#pragma once

#include <span>
#include <vector>

#include "neat/genome.h"

namespace neatfx::net {

struct GraphWalkNetwork {
    struct Incoming {
        int source;  ///< index into the value array (dense index, not a node id)
        float weight;
    };
    struct Node {
        int index;  ///< dense index of this node's value
        neat::Activation activation;
        std::vector<Incoming> incoming;
    };

    int num_inputs = 0;              ///< without the bias
    int num_values = 0;              ///< size of the value array
    std::vector<int> input_index;    ///< dense index of each input
    int bias_index = -1;             ///< dense index of the bias node, or -1
    std::vector<int> output_index;   ///< dense index of each output
    std::vector<Node> order;         ///< non-input nodes in evaluation (topological) order

    /// Builds from the enabled connections of a feed-forward genome, pruned like net::compile
    /// (so its values equal the reference evaluator's). Nodes on a cycle are dropped with
    /// their connections here; net/program.h handles recurrence.
    static GraphWalkNetwork build(const neat::Genome& genome);

    /// Evaluates one sample. `values` is scratch of size num_values; inputs.size() == num_inputs.
    void activate(std::span<const float> inputs, std::span<float> outputs,
                  std::span<float> values) const;
};

}  // namespace neatfx::net
