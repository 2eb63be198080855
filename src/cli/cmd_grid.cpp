// `neatfx grid --class C [--seed N] -o OUT.png`: the nine random candidates an editor session of
// that class and seed starts with, as a captioned 3x3 contact sheet (the editor's main screen
// without a display); `neatfx gallery --class C --resets N -o DIR`: one such sheet per reset;
// `neatfx sheet FILE... -o OUT.png`: effect files side by side, each captioned with its name.
#include <algorithm>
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
#include "evo/descriptor.h"
#include "iec/session.h"
#include "render/sheets.h"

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

/// The sheet of a session's nine: each cell's picture at `warmup` seconds and its caption (slot,
/// activation, shape; inputs; the motion kind the descriptor sees). "" or the error.
std::string nine_sheet(const iec::Session& session, GlSetup& gl, int cell, double warmup, render::Image& sheet) {
    std::vector<render::SheetCell> cells;
    render::FrameOptions fo;
    fo.width = fo.height = cell;
    for (int slot = 0; slot < iec::kCandidates; ++slot) {
        std::string error;
        auto view = render::OffscreenEffect::create(session.candidate(slot).effect, fo, gl.renderer, &error);
        if (!view) return "candidate " + std::to_string(slot + 1) + ": " + error;
        const iec::Caption c = session.caption(slot);
        const evo::MotionKind kind = evo::classify(evo::describe(session.candidate(slot).effect));
        cells.push_back({view->frame_at(warmup),
                         {std::to_string(slot + 1) + "  " + c.activation + " | " + c.shape, c.inputs,
                          std::string(evo::motion_kind_name(kind))}});
    }
    sheet = render::contact_sheet(cells, 3, 3, 6, {16, 16, 22, 255});
    return "";
}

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
    render::Image sheet;
    if (const std::string e = nine_sheet(session, *gl, o.cell, o.warmup, sheet); !e.empty()) return fail(e);
    print_warnings(kCmd, gl->renderer);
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

struct GalleryOptions {
    std::string cls = "generic";
    int resets = 4;
    uint64_t seed = 1;
    std::string dir;
    int cell = 200;
    double warmup = 2.5;
};

int run_gallery(const GalleryOptions& o) {
    const auto started = std::chrono::steady_clock::now();
    const auto cls = fx::class_from_name(o.cls);
    if (!cls) return fail_with("gallery", "unknown class \"" + o.cls + "\"");
    std::error_code ec;
    std::filesystem::create_directories(o.dir, ec);
    if (!std::filesystem::is_directory(o.dir)) return fail_with("gallery", o.dir + ": cannot make the folder");
    auto gl = start_gl("gallery");
    if (!gl) return 1;
    ProgressBar bar("resets");
    for (int r = 0; r < o.resets; ++r) {
        const iec::Session session(o.seed + static_cast<uint64_t>(r), *cls);  // the editor's reset
        render::Image sheet;
        if (const std::string e = nine_sheet(session, *gl, o.cell, o.warmup, sheet); !e.empty())
            return fail_with("gallery", e);
        const auto path = std::filesystem::path(o.dir) / (o.cls + "_" + std::to_string(o.seed + static_cast<uint64_t>(r)) + ".png");
        if (const std::string e = render::write_png(path, sheet); !e.empty()) return fail_with("gallery", e);
        bar.update(r + 1, o.resets);
    }
    std::printf("wrote %d sheets of nine %s candidates to %s (seeds %llu..%llu, %.2f s)\n", o.resets, o.cls.c_str(),
                o.dir.c_str(), static_cast<unsigned long long>(o.seed),
                static_cast<unsigned long long>(o.seed + static_cast<uint64_t>(o.resets) - 1), seconds_since(started));
    return 0;
}

void register_gallery(CLI::App& app) {
    auto o = std::make_shared<GalleryOptions>();
    auto* cmd = app.add_subcommand("gallery", "Render the nine of N resets of a class, one contact sheet per reset");
    cmd->add_option("--class", o->cls, "Effect class")
        ->capture_default_str()
        ->check(CLI::IsMember({"generic", "beam", "plane", "trail"}));
    cmd->add_option("--resets", o->resets, "Resets (sheets)")->capture_default_str()->check(CLI::Range(1, 1000));
    cmd->add_option("--seed", o->seed, "Seed of the first reset (reset k: seed + k)")->capture_default_str();
    cmd->add_option("-o,--output", o->dir, "Output folder")->required();
    cmd->add_option("--cell", o->cell, "Cell side, pixels")->capture_default_str()->check(CLI::Range(32, 1024));
    cmd->add_option("--warmup", o->warmup, "Seconds simulated before the pictures")->capture_default_str();
    cmd->callback([o] { throw CLI::RuntimeError(run_gallery(*o)); });
}

struct SheetOptions {
    std::vector<std::string> files;
    std::string out;
    int columns = 6;
    int cell = 160;
    double warmup = 3.0;
};

constexpr int kMaxSheetFiles = 256;

/// Each file's picture at `warmup` seconds, captioned with its name (the file's stem), its class
/// and shape, and the motion kind the descriptor sees.
int run_sheet(const SheetOptions& o) {
    const auto started = std::chrono::steady_clock::now();
    if (o.files.size() > size_t(kMaxSheetFiles)) return fail_with("sheet", "at most " + std::to_string(kMaxSheetFiles) + " files");
    const std::filesystem::path out(o.out);
    if (out.extension() != ".png") return fail_with("sheet", o.out + ": the output must be a .png");
    if (const std::string bad = check_output_path(out); !bad.empty()) return fail_with("sheet", bad);
    std::vector<evo::EffectAsset> assets;
    for (const std::string& f : o.files) {
        auto asset = load_for_render("sheet", f);
        if (!asset) return 1;
        assets.push_back(std::move(*asset));
    }
    auto gl = start_gl("sheet");
    if (!gl) return 1;
    render::FrameOptions fo;
    fo.width = fo.height = o.cell;
    std::vector<render::SheetCell> cells;
    ProgressBar bar("effects");
    for (size_t i = 0; i < assets.size(); ++i) {
        const fx::Effect& e = assets[i].effect.get();
        fo.style.texture_dir = std::filesystem::path(o.files[i]).parent_path();
        std::string error;
        auto view = render::OffscreenEffect::create(assets[i].effect, fo, gl->renderer, &error);
        if (!view) return fail_with("sheet", o.files[i] + ": " + error);
        const evo::MotionKind kind = evo::classify(evo::describe(assets[i].effect));
        cells.push_back({view->frame_at(o.warmup),
                         {std::filesystem::path(o.files[i]).stem().string(),
                          std::string(fx::class_name(e.cls)) + " | " + std::string(fx::shape_name(e.settings.shape)),
                          std::string(evo::motion_kind_name(kind))}});
        bar.update(int(i) + 1, int(assets.size()));
    }
    const render::Image sheet = render::contact_sheet(cells, std::min(o.columns, int(cells.size())), 3, 6, {16, 16, 22, 255});
    print_warnings("sheet", gl->renderer);
    if (const std::string e = render::write_png(out, sheet); !e.empty()) return fail_with("sheet", e);
    std::printf("wrote %s (%zu effects, %dx%d, %.2f s)\n", o.out.c_str(), cells.size(), sheet.width, sheet.height,
                seconds_since(started));
    return 0;
}

void register_sheet(CLI::App& app) {
    auto o = std::make_shared<SheetOptions>();
    auto* cmd = app.add_subcommand("sheet", "Render effect files side by side as a captioned contact sheet");
    cmd->add_option("files", o->files, "Effect files (.neatfx), in sheet order")->required();
    cmd->add_option("-o,--output", o->out, "Output image (.png)")->required();
    cmd->add_option("--columns", o->columns, "Cells per row")->capture_default_str()->check(CLI::Range(1, 32));
    cmd->add_option("--cell", o->cell, "Cell side, pixels")->capture_default_str()->check(CLI::Range(32, 1024));
    cmd->add_option("--warmup", o->warmup, "Seconds simulated before the pictures")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 3600.0));
    cmd->callback([o] { throw CLI::RuntimeError(run_sheet(*o)); });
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
