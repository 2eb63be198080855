// Structure-of-arrays particle columns handed to an evaluator: one float array per input, per
// output and per state slot of a Program, each at least `count` long; and the columns the caller
// reads next, which the evaluator fetches into cache while it computes.
#pragma once

#include <cstddef>
#include <span>

namespace neatfx::net {

struct BatchIO {
    std::span<const float* const> inputs;  ///< Program::num_inputs columns, read only
    std::span<float* const> outputs;       ///< Program::num_outputs columns, written
    /// Program::num_state_slots columns, read (previous activation) then overwritten (this one).
    /// Zero a particle's state when it spawns. Output and state columns must not overlap
    /// any other column.
    std::span<float* const> state;
    /// Columns of the caller's next work, `prefetch_lanes` floats each: fetched into cache while
    /// this evaluation computes (for a caller whose data is out of cache), so memory streams under
    /// the arithmetic. Changes no result.
    std::span<const float* const> prefetch = {};
    size_t prefetch_lanes = 0;
};

}  // namespace neatfx::net
