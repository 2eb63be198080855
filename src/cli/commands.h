// Subcommands of the neatfx command line. Each register_* adds one subcommand (with its options
// and its callback) to the app.
#pragma once

#include <CLI/CLI.hpp>

namespace neatfx::cli {

/// `neatfx xor`: the 2002 XOR experiment, proof that neat/ is real NEAT.
void register_xor(CLI::App& app);

/// Runs the XOR demo with a few runs (what `neatfx` does until the editor exists).
int run_xor_demo();

/// `neatfx bench ...`: benchmark groups (`bench net`: the network evaluators).
void register_bench(CLI::App& app);

}  // namespace neatfx::cli
