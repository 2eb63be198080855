// The reference evaluator: one particle at a time, the obvious loop over a Program's nodes.
// It is the truth the batched evaluator is tested against (net/program.h gives the semantics).
#pragma once

#include <cstddef>
#include <span>

#include "net/batch_io.h"
#include "net/program.h"

namespace neatfx::net {

/// Activates one particle. inputs: num_inputs values; outputs: num_outputs values written;
/// state: num_state_slots values, read (previous activation, 0 at spawn) and overwritten;
/// values: num_values scratch, left holding every dense value of this activation.
void reference_activate(const Program& program, std::span<const float> inputs,
                        std::span<float> outputs, std::span<float> state,
                        std::span<float> values);

/// Activates `count` particles of structure-of-arrays columns, one particle at a time.
/// Allocates one scratch array per call.
void reference_evaluate(const Program& program, const BatchIO& io, size_t count);

}  // namespace neatfx::net
