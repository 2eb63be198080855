// `neatfx flipbook FILE.neatfx -o SHEET.png --grid 8x8 --cell 128 [--loop] [--fps F]`: a sprite
// sheet game engines read as is (frames left to right, then top to bottom; transparent
// background, straight alpha, colour bled into transparent pixels) and SHEET.json beside it.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/render_cli_util.h"
#include "export/export.h"

namespace neatfx::cli {

namespace {

struct FlipbookCliOptions {
    std::string input, out;
    std::string grid = "8x8";
    int cell = 128;
    double fps = 30.0;
    double warmup = 3.0;
    bool loop = false;
    ViewCliOptions view;
};

constexpr const char* kCmd = "flipbook";

int fail(const std::string& message) { return fail_with(kCmd, message); }

int run_flipbook(const FlipbookCliOptions& o) {
    const auto started = std::chrono::steady_clock::now();
    const std::filesystem::path out(o.out);
    if (out.extension() != ".png") return fail(o.out + ": the sheet must be a .png");
    int columns = 0, rows = 0;
    char x = 0, extra = 0;
    if (std::sscanf(o.grid.c_str(), "%d%c%d%c", &columns, &x, &rows, &extra) != 3 || x != 'x') {
        return fail("--grid \"" + o.grid + "\": expected CxR, e.g. 8x8");
    }
    exports::Request request;
    request.kind = exports::Kind::Flipbook;
    request.output = out;
    request.flipbook.columns = columns;
    request.flipbook.rows = rows;
    request.flipbook.cell = o.cell;
    request.flipbook.fps = o.fps;
    request.flipbook.warmup = o.warmup;
    request.flipbook.loop = o.loop;
    request.effect_name = o.input;
    if (const std::string bad = apply_view_options(o.view, o.input, request.frame); !bad.empty()) return fail(bad);
    if (const std::string bad = check_output_path(out); !bad.empty()) return fail(bad);
    if (const std::string bad = exports::check_request(request); !bad.empty()) return fail(bad);

    auto file = load_for_render(kCmd, o.input);
    if (!file) return 1;
    const exports::Result result = run_export_with_bars(request, file->effect, {"flipbook", nullptr, nullptr});
    print_warnings(kCmd, result.warnings);
    if (!result.ok()) return fail(result.error);
    const int frames = exports::frame_count(request);
    std::printf("wrote %s (%dx%d frames of %dpx, %d frames at %g fps = %.2f s%s) and %s (%.2f s)\n",
                o.out.c_str(), columns, rows, o.cell, frames, o.fps, frames / o.fps,
                o.loop ? ", looping" : "", exports::sidecar_path(out).string().c_str(),
                seconds_since(started));
    return 0;
}

}  // namespace

void register_flipbook(CLI::App& app) {
    auto o = std::make_shared<FlipbookCliOptions>();
    auto* cmd = app.add_subcommand("flipbook", "Render an effect to a sprite-sheet flipbook (PNG + JSON sidecar)");
    cmd->add_option("file", o->input, "Effect file (.neatfx)")->required();
    cmd->add_option("-o,--output", o->out, "Sheet image (.png); SHEET.json is written beside it")->required();
    cmd->add_option("--grid", o->grid, "Columns x rows, e.g. 8x8")->capture_default_str();
    cmd->add_option("--cell", o->cell, "Cell side, pixels")->capture_default_str();
    cmd->add_option("--fps", o->fps, "Frames per second")->capture_default_str();
    cmd->add_option("--warmup", o->warmup, "Seconds simulated before frame 0")->capture_default_str();
    cmd->add_flag("--loop", o->loop, "Cross-fade so the last frame leads back into the first");
    add_view_options(*cmd, o->view);
    cmd->callback([o] { throw CLI::RuntimeError(run_flipbook(*o)); });
}

}  // namespace neatfx::cli
