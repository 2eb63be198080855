// neatfx: evolve particle effects. With no subcommand this opens the editor; until the editor
// exists it runs the XOR demo and says so.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
    CLI::App app{"neatfx: evolve particle effects with NEAT (NEAT Particles, Hastings et al. 2007)"};
    app.require_subcommand(0, 1);
    neatfx::cli::register_xor(app);
    neatfx::cli::register_bench(app);
    CLI11_PARSE(app, argc, argv);
    if (app.get_subcommands().empty()) {
        std::printf("neatfx: the editor is not built yet; running the XOR demo instead "
                    "(see `neatfx --help` for the commands).\n");
        return neatfx::cli::run_xor_demo();
    }
    return 0;
}
