// `neatfx render FILE.neatfx -o OUT.png|OUT.gif`: one frame after a warm-up as a PNG, or an
// animated GIF of --frames frames at --fps, rendered headless (EGL, no display needed).
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/render_cli_util.h"
#include "export/export.h"
#include "render/gif.h"
#include "render/offscreen.h"

namespace neatfx::cli {

namespace {

struct RenderOptions {
    std::string input, out;
    std::optional<int> frames;
    double fps = 30.0;
    std::string size = "512x512";
    double warmup = 3.0;
    std::string background = "#05050a";
    bool ground_grid = false;
    bool gpu = false;
    ViewCliOptions view;
};

constexpr const char* kCmd = "render";

int fail(const std::string& message) { return fail_with(kCmd, message); }

int run_render(const RenderOptions& o) {
    const auto started = std::chrono::steady_clock::now();
    const std::filesystem::path out(o.out);
    const std::string ext = out.extension().string();
    const bool gif = ext == ".gif" || ext == ".GIF";
    if (!gif && ext != ".png" && ext != ".PNG") return fail(o.out + ": the output must end in .png or .gif");
    const int frames = o.frames.value_or(gif ? 60 : 1);
    if (!gif && frames != 1) return fail("a PNG holds one frame; write a .gif for --frames > 1");
    if (frames < 1 || frames > 10000) return fail("--frames must be 1..10000");
    if (!(o.fps > 0.0) || o.fps > (gif ? render::kMaxGifFps : 1000.0)) {
        return fail("--fps must be in (0, 50] for a GIF");
    }
    if (!(o.warmup >= 0.0) || o.warmup > 3600.0) return fail("--warmup must be 0..3600 seconds");
    const auto size = parse_size(o.size);
    if (!size) return fail("--size \"" + o.size + "\": expected WxH, each side 1..8192 pixels");
    render::FrameOptions fo;
    fo.width = size->first;
    fo.height = size->second;
    if (const std::string bad = apply_view_options(o.view, o.input, fo); !bad.empty()) return fail(bad);
    const auto bg = parse_colour(o.background);
    if (!bg) return fail("--background \"" + o.background + "\": expected #RRGGBB");
    fo.background = *bg;
    fo.style.ground_grid = o.ground_grid;
    fo.gpu = o.gpu;
    if (const std::string bad = check_output_path(out); !bad.empty()) return fail(bad);

    exports::Request request;
    request.kind = gif ? exports::Kind::Gif : exports::Kind::Png;
    request.output = out;
    request.frame = fo;
    request.frames = frames;
    request.flipbook.fps = o.fps;  // a GIF's timing lives in the flipbook record (export.h)
    request.flipbook.warmup = o.warmup;
    request.effect_name = o.input;
    if (const std::string bad = exports::check_request(request); !bad.empty()) return fail(bad);

    auto file = load_for_render(kCmd, o.input);
    if (!file) return 1;
    const exports::Result result = run_export_with_bars(request, file->effect, {"rendering", "encoding "});
    print_warnings(kCmd, result.warnings);
    if (!result.ok()) return fail(result.error);
    if (!gif) {
        std::printf("wrote %s (%dx%d, t = %.2f s, seed %llu, %.2f s)\n", o.out.c_str(), fo.width,
                    fo.height, o.warmup, static_cast<unsigned long long>(o.view.seed),
                    seconds_since(started));
    } else {
        std::printf("wrote %s (%dx%d, %d frames at %g fps, seed %llu, %.2f s)\n", o.out.c_str(),
                    fo.width, fo.height, frames, o.fps, static_cast<unsigned long long>(o.view.seed),
                    seconds_since(started));
    }
    return 0;
}

}  // namespace

void register_render(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    auto* cmd = app.add_subcommand("render", "Render an effect headless to a PNG (one frame) or an animated GIF");
    cmd->add_option("file", o->input, "Effect file (.neatfx)")->required();
    cmd->add_option("-o,--output", o->out, "Output image: .png (one frame) or .gif (animation)")->required();
    cmd->add_option("--frames", o->frames, "GIF frames (default 60; PNG: 1)");
    cmd->add_option("--fps", o->fps, "Frames per second of the animation (GIF: at most 50)")->capture_default_str();
    cmd->add_option("--size", o->size, "Image size WxH, pixels")->capture_default_str();
    cmd->add_option("--warmup", o->warmup, "Seconds simulated before the (first) frame")->capture_default_str();
    add_view_options(*cmd, o->view);
    cmd->add_option("--background", o->background, "Background colour #RRGGBB")->capture_default_str();
    cmd->add_flag("--ground-grid", o->ground_grid, "Draw a ground grid under the system");
    cmd->add_flag("--gpu", o->gpu,
                  "Simulate on the GPU (generic effects, OpenGL 4.3 compute) and draw straight from its buffer");
    cmd->callback([o] { throw CLI::RuntimeError(run_render(*o)); });
}

}  // namespace neatfx::cli
