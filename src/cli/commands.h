// Subcommands of the neatfx command line. Each register_* adds one subcommand (with its options
// and its callback) to the app.
#pragma once

#include <CLI/CLI.hpp>

namespace neatfx::cli {

/// `neatfx xor`: the 2002 XOR experiment, proof that neat/ is real NEAT.
void register_xor(CLI::App& app);

/// `neatfx bench ...`: benchmark groups (`bench net`: the network evaluators; `bench sim`: the
/// simulation step).
void register_bench(CLI::App& app);

/// `neatfx bench sim`: adds the subcommand to the `bench` group (src/cli/cmd_bench_sim.cpp).
void register_bench_sim(CLI::App& bench);
/// `neatfx bench variety`: the nine of a reset, per class (src/cli/cmd_bench_variety.cpp).
void register_bench_variety(CLI::App& bench);
/// `neatfx bench evolve`: the simulated designer and the targets (src/cli/cmd_bench_evolve.cpp).
void register_bench_evolve(CLI::App& bench);
/// `neatfx bench evolve-to`: the search toward each frozen target (src/cli/cmd_bench_evolve_to.cpp).
void register_bench_evolve_to(CLI::App& bench);
/// `neatfx bench gpu`: the generated GPU step against the CPU (src/cli/cmd_bench_gpu.cpp).
void register_bench_gpu(CLI::App& bench);

/// Effect-file subcommands (src/cli/cmd_random.cpp, cmd_mutate.cpp, cmd_cross.cpp,
/// cmd_offspring.cpp, cmd_validate.cpp, cmd_info.cpp): `neatfx random|mutate|cross|offspring|validate|info`.
void register_random(CLI::App& app);
void register_mutate(CLI::App& app);
void register_cross(CLI::App& app);
void register_offspring(CLI::App& app);
/// `neatfx evolve-to` (src/cli/cmd_evolve_to.cpp).
void register_evolve_to(CLI::App& app);
void register_validate(CLI::App& app);
void register_info(CLI::App& app);

/// Rendering subcommands, headless through EGL (src/cli/cmd_render.cpp, cmd_flipbook.cpp,
/// cmd_grid.cpp): `neatfx render|flipbook|grid`.
void register_render(CLI::App& app);
void register_flipbook(CLI::App& app);
void register_grid(CLI::App& app);
/// `neatfx gallery`: the nine of N resets of a class (src/cli/cmd_grid.cpp).
void register_gallery(CLI::App& app);
/// `neatfx sheet`: effect files as one captioned contact sheet (src/cli/cmd_grid.cpp).
void register_sheet(CLI::App& app);

/// `neatfx export glsl|godot|vfxgraph|niagara`: generated shader code for the GPU and game engines
/// (src/cli/cmd_export.cpp).
void register_export(CLI::App& app);

/// `neatfx serve` and `neatfx publish`: the gallery server and its command-line client
/// (src/cli/cmd_serve.cpp).
void register_serve(CLI::App& app);
void register_publish(CLI::App& app);
/// `neatfx bench serve`: readers and publishers against a gallery server (src/cli/cmd_bench_serve.cpp).
void register_bench_serve(CLI::App& bench);

/// What `neatfx` with no subcommand does when the editor cannot open (no display): renders
/// the nine random generic candidates of a fresh seed to candidates.png beside the executable
/// (build/candidates.png) and says where. Returns the exit code.
int run_default_grid();

}  // namespace neatfx::cli
