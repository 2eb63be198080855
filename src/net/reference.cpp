// Reference evaluator: per particle, per node in program order, sum = sum + value * weight over
// the node's edges in order (no fused multiply-add), then the scalar activation. The batched
// evaluator repeats exactly these operations per lane, so the two agree bit for bit.
#include "net/reference.h"

#include <vector>

#include "net/activation.h"

namespace neatfx::net {

void reference_activate(const Program& p, std::span<const float> inputs,
                        std::span<float> outputs, std::span<float> state,
                        std::span<float> values) {
    for (uint32_t i = 0; i < p.num_inputs; ++i) values[i] = inputs[i];
    if (p.has_bias) values[p.bias_index()] = 1.0f;
    for (uint32_t k = 0; k < p.num_state_slots; ++k) values[p.state_begin() + k] = state[k];
    for (const ProgramNode& node : p.nodes) {
        float sum = 0.0f;
        for (uint32_t e = node.first_edge; e < node.first_edge + node.num_edges; ++e)
            sum += values[p.edge_source[e]] * p.edge_weight[e];
        values[node.index] = activate(node.activation, sum);
    }
    for (uint32_t k = 0; k < p.num_state_slots; ++k) state[k] = values[p.state_source[k]];
    for (uint32_t o = 0; o < p.num_outputs; ++o) outputs[o] = values[p.output_index[o]];
}

void reference_evaluate(const Program& p, const BatchIO& io, size_t count) {
    std::vector<float> values(p.num_values), in(p.num_inputs), out(p.num_outputs),
        state(p.num_state_slots);
    for (size_t i = 0; i < count; ++i) {
        for (uint32_t c = 0; c < p.num_inputs; ++c) in[c] = io.inputs[c][i];
        for (uint32_t k = 0; k < p.num_state_slots; ++k) state[k] = io.state[k][i];
        reference_activate(p, in, out, state, values);
        for (uint32_t o = 0; o < p.num_outputs; ++o) io.outputs[o][i] = out[o];
        for (uint32_t k = 0; k < p.num_state_slots; ++k) io.state[k][i] = state[k];
    }
}

}  // namespace neatfx::net
