// neatfx: evolve particle effects. With no subcommand this opens the editor (src/app/); without
// a display it renders the nine candidates headless to a PNG and says so.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "app/app.h"
#include "cli/commands.h"
#include "fx/heap.h"
#include "fx/settings.h"

int main(int argc, char** argv) {
    neatfx::fx::keep_freed_heap();  // a new generation's descriptors reuse the heap (fx/heap.h)
    CLI::App app{"neatfx: evolve particle effects with NEAT (NEAT Particles, Hastings et al. 2007)"};
    app.require_subcommand(0, 1);
    // The editor's options (no subcommand); documented in README.md, "The editor".
    neatfx::app::AppOptions editor;
    std::string session, capture;
    uint64_t seed = 0;
    app.add_option("--session", session, "the editor's session file (default: "
                   + neatfx::app::default_session_path().string() + "); reopened where it was");
    app.add_option("--seed", seed, "seed of a new session (default: from the OS)");
    std::string cls = "generic";
    app.add_option("--class", cls, "class of a new session's candidates (an existing session keeps its own)")
        ->capture_default_str()
        ->check(CLI::IsMember({"generic", "beam", "plane", "trail"}));
    app.add_option("--test-capture", capture, "tests: write DIR/state.json, a PNG per F12 and at exit");
    app.add_option("--frames", editor.frames, "tests: quit the editor after N frames")->check(CLI::NonNegativeNumber);
    app.add_option("--bench-frames", editor.bench_frames,
                   "benchmark: open the editor, time N frames after a warm-up, print the frame times, quit")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--json", editor.bench_json, "with --bench-frames: the report as one JSON object");
    app.add_option("--quality", editor.quality,
                   "draw at a fixed quality level (0 full, 1 plain glow); default: adapts")
        ->check(CLI::Range(0, 1));
    neatfx::cli::register_xor(app);
    neatfx::cli::register_bench(app);
    neatfx::cli::register_random(app);
    neatfx::cli::register_mutate(app);
    neatfx::cli::register_offspring(app);
    neatfx::cli::register_evolve_to(app);
    neatfx::cli::register_cross(app);
    neatfx::cli::register_validate(app);
    neatfx::cli::register_info(app);
    neatfx::cli::register_render(app);
    neatfx::cli::register_flipbook(app);
    neatfx::cli::register_grid(app);
    neatfx::cli::register_gallery(app);
    neatfx::cli::register_sheet(app);
    neatfx::cli::register_export(app);
    neatfx::cli::register_serve(app);
    neatfx::cli::register_publish(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a subcommand's own exit code
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; every usage error exits 2 (CLI11's own codes vary).
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (app.get_subcommands().empty()) {
        editor.session = session;
        editor.test_capture = capture;
        if (app.count("--seed") > 0) editor.seed = seed;
        editor.cls = *neatfx::fx::class_from_name(cls);
        if (neatfx::app::display_available()) return neatfx::app::run_editor(editor);
        std::printf("neatfx: no display: rendering the nine candidates headless to build/candidates.png\n");
        return neatfx::cli::run_default_grid();
    }
    return 0;
}
