// `neatfx grid --class C [--seed N] -o OUT.png`: the nine random candidates an editor session of
// that class and seed starts with, rendered headless in a 3x3 contact sheet with their captions
// (activation, generation shape, inputs): the editor's main screen without a display.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "cli/commands.h"
#include "cli/effect_cli_util.h"
#include "cli/render_cli_util.h"
#include "iec/session.h"
#include "render/exports.h"

namespace neatfx::cli {

namespace {

struct GridOptions {
    std::string cls = "generic";
    std::optional<uint64_t> seed;
    std::string out;
    int cell = 256;
    double warmup = 3.0;
};

constexpr const char* kCmd = "grid";

int fail(const std::string& message) { return fail_with(kCmd, message); }

int run_grid(const GridOptions& o) {
    const auto started = std::chrono::steady_clock::now();
    const auto cls = fx::class_from_name(o.cls);
    if (!cls) return fail("unknown class \"" + o.cls + "\"");
    if (o.cell < 32 || o.cell > 2048) return fail("--cell must be 32..2048 pixels");
    if (!(o.warmup >= 0.0) || o.warmup > 3600.0) return fail("--warmup must be 0..3600 seconds");
    const std::filesystem::path out(o.out);
    if (out.extension() != ".png") return fail(o.out + ": the output must be a .png");
    if (const std::string bad = check_output_path(out); !bad.empty()) return fail(bad);
    const uint64_t seed = seed_or_fresh(o.seed);

    auto gl = start_gl(kCmd);
    if (!gl) return 1;
    const iec::Session session(seed, *cls);
    std::vector<render::SheetCell> cells;
    render::FrameOptions fo;
    fo.width = fo.height = o.cell;
    {
        ProgressBar bar("candidates");
        for (int slot = 0; slot < iec::kCandidates; ++slot) {
            std::string error;
            auto view = render::OffscreenEffect::create(session.candidate(slot).effect, fo,
                                                        gl->renderer, &error);
            if (!view) return fail("candidate " + std::to_string(slot + 1) + ": " + error);
            const iec::Caption c = session.caption(slot);
            cells.push_back({view->frame_at(o.warmup),
                             {std::to_string(slot + 1) + "  " + c.activation + " | " + c.shape,
                              c.inputs}});
            bar.update(slot + 1, iec::kCandidates);
        }
    }
    print_warnings(kCmd, gl->renderer);
    const render::Image sheet = render::contact_sheet(cells, 3, 2, 6, {16, 16, 22, 255});
    if (const std::string e = render::write_png(out, sheet); !e.empty()) return fail(e);
    std::printf("wrote %s (9 %s candidates, seed %llu, %dx%d, %.2f s)\n", o.out.c_str(),
                o.cls.c_str(), static_cast<unsigned long long>(seed), sheet.width, sheet.height,
                seconds_since(started));
    return 0;
}

}  // namespace

void register_grid(CLI::App& app) {
    auto o = std::make_shared<GridOptions>();
    auto* cmd = app.add_subcommand("grid", "Render nine random candidates of a class as a 3x3 contact sheet");
    cmd->add_option("--class", o->cls, "Effect class")
        ->capture_default_str()
        ->check(CLI::IsMember({"generic", "beam", "plane", "trail"}));
    cmd->add_option("--seed", o->seed, "Session seed (default: a fresh one, printed)");
    cmd->add_option("-o,--output", o->out, "Output image (.png)")->required();
    cmd->add_option("--cell", o->cell, "Cell side, pixels")->capture_default_str();
    cmd->add_option("--warmup", o->warmup, "Seconds simulated before the picture")->capture_default_str();
    cmd->callback([o] { throw CLI::RuntimeError(run_grid(*o)); });
}

int run_default_grid() {
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
    if (ec || dir.empty()) dir = std::filesystem::current_path(ec);
    GridOptions o;
    o.out = (dir / "candidates.png").string();
    return run_grid(o);
}

}  // namespace neatfx::cli
