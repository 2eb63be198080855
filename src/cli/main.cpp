// neatfx: evolve particle effects. With no subcommand this opens the editor; until the editor
// exists it renders the nine candidates headless to a PNG and says so.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
    CLI::App app{"neatfx: evolve particle effects with NEAT (NEAT Particles, Hastings et al. 2007)"};
    app.require_subcommand(0, 1);
    neatfx::cli::register_xor(app);
    neatfx::cli::register_bench(app);
    neatfx::cli::register_random(app);
    neatfx::cli::register_mutate(app);
    neatfx::cli::register_cross(app);
    neatfx::cli::register_validate(app);
    neatfx::cli::register_info(app);
    neatfx::cli::register_render(app);
    neatfx::cli::register_flipbook(app);
    neatfx::cli::register_grid(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a subcommand's own exit code
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; every usage error exits 2 (CLI11's own codes vary).
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (app.get_subcommands().empty()) {
        std::printf("neatfx: the editor is not built yet: rendering the nine candidates headless "
                    "to build/candidates.png\n");
        return neatfx::cli::run_default_grid();
    }
    return 0;
}
