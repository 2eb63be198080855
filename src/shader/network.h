// A compiled network (net::Program) as straight-line statements: one variable per dense value,
// each node's sum in the program's edge order (the canonical order every evaluator repeats),
// then its activation written out inline (the same rational tanh as net/), so no back end needs
// helper functions (docs/architecture.md, "Generated shaders").
#pragma once

#include <span>
#include <string>
#include <vector>

#include "net/program.h"
#include "neat/activation.h"
#include "shader/writer.h"

namespace neatfx::shader {

/// Writes `x` bounded by tanh into a new float `out`: net/'s rational fit on x clamped to
/// +-9.1, result clamped to [-1, 1]. `x` must be NaN-free; `tmp` prefixes the temporaries.
void write_tanh(Writer& w, const std::string& out, const std::string& x, const std::string& tmp);

/// "(isnan(x) ? 0.0 : x)": NaN -> 0, the first step of every bound.
std::string nan_to_zero(const std::string& x);

/// Writes activation `a` of `sum` into a new float `out` exactly as net/activation.h defines it
/// (NaN -> 0, input clamped to +-64; tangent clamped to +-4).
void write_activation(Writer& w, neat::Activation a, const std::string& out, const std::string& sum);

/// Writes the network: input k is the expression inputs[k]; the bias is 1. Returns the variable
/// holding each output, in program output order. Throws GenerateError for a program with
/// recurrent connections (per-particle network state the generated code does not carry) or a
/// weight that is not finite.
std::vector<std::string> write_network(Writer& w, const net::Program& program,
                                       std::span<const std::string> inputs);

}  // namespace neatfx::shader
