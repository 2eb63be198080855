// Helpers shared by the rendering subcommands (render, flipbook, grid): option parsing, the
// headless GL start-up, loading the effect, and terminal progress bars (one per export phase). Every failure prints
// "neatfx CMD: what went wrong" to stderr and the caller returns a non-zero exit code.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include "export/export.h"
#include "io/effect_file.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/renderer.h"

namespace neatfx::cli {

/// The headless context and a renderer on it (the context first, so it is destroyed last).
struct GlSetup {
    render::HeadlessContext context;
    render::Renderer renderer;
};

/// Starts headless GL; on failure prints "neatfx CMD: headless OpenGL: ..." and returns nullopt.
std::optional<GlSetup> start_gl(const char* cmd);

/// "WxH" (e.g. 512x512) with each side 1..render::kMaxTargetSide, else nullopt.
std::optional<std::pair<int, int>> parse_size(const std::string& text);
/// "#RRGGBB" or "RRGGBB" (optionally "#RRGGBBAA"), else nullopt; channels 0..1.
std::optional<glm::vec4> parse_colour(const std::string& text);

/// The view options `render` and `flipbook` share.
struct ViewCliOptions {
    std::string camera;  ///< "yaw,pitch,dist"; "" = auto-framed
    uint64_t seed = 1;   ///< simulation seed
    std::string blend;   ///< "additive", "alpha" or "" (the effect's own)
    bool trail_ribbon = false;
};

/// Adds --camera, --seed, --blend and --trail-ribbon to `cmd`, writing into `o` (which must
/// outlive the parse).
void add_view_options(CLI::App& cmd, ViewCliOptions& o);

/// Sets fo's seed, camera, blend, trail ribbon and texture folder (the folder of `input`, the
/// effect file) from `o`. "" or the message for a bad --camera.
std::string apply_view_options(const ViewCliOptions& o, const std::string& input, render::FrameOptions& fo);

/// Prints "neatfx CMD: message" to stderr and returns 1 (the subcommands' failure exit code).
int fail_with(const char* cmd, const std::string& message);

/// Loads an effect file; on failure prints the loader's message and returns nullopt.
std::optional<evo::EffectAsset> load_for_render(const char* cmd, const std::string& path);

/// "" if `out` can be created (its folder exists and is a folder), else a message, so a long
/// render fails before it starts rather than after.
std::string check_output_path(const std::filesystem::path& out);

/// Prints the renderer's warnings (e.g. a texture that fell back to the glow) to stderr.
void print_warnings(const char* cmd, render::Renderer& renderer);
/// Prints "neatfx CMD: warning: W" to stderr for each warning.
void print_warnings(const char* cmd, const std::vector<std::string>& warnings);

/// A one-line progress bar on stderr, drawn only when stderr is a terminal.
class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    ~ProgressBar();
    /// Redraws for `done` of `total` (at most about 20 times a second).
    void update(int done, int total);

private:
    std::string label_;
    bool active_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point last_{};
};

/// exports::run_export on this thread with a ProgressBar per phase that has a label (rendering,
/// encoding, writing; nullptr = none) and more than one step; each bar ends before the next.
exports::Result run_export_with_bars(const exports::Request& request, const fx::CheckedEffect& effect,
                                     std::array<const char*, 3> labels);

/// Seconds since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace neatfx::cli
