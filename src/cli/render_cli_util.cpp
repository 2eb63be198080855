#include "cli/render_cli_util.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <system_error>

#include <unistd.h>

#include "render/camera.h"
#include "render/render_target.h"

namespace neatfx::cli {

std::optional<GlSetup> start_gl(const char* cmd) {
    std::string error;
    auto context = render::create_headless_context(&error);
    if (!context) {
        std::fprintf(stderr, "neatfx %s: %s\n", cmd, error.c_str());
        return std::nullopt;
    }
    auto renderer = render::Renderer::create(&error);
    if (!renderer) {
        std::fprintf(stderr, "neatfx %s: renderer: %s\n", cmd, error.c_str());
        return std::nullopt;
    }
    return GlSetup{std::move(*context), std::move(*renderer)};
}

std::optional<std::pair<int, int>> parse_size(const std::string& text) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X')) {
        return std::nullopt;
    }
    if (w < 1 || h < 1 || w > render::kMaxTargetSide || h > render::kMaxTargetSide) {
        return std::nullopt;
    }
    return std::pair{w, h};
}

std::optional<glm::vec4> parse_colour(const std::string& text) {
    std::string s = !text.empty() && text[0] == '#' ? text.substr(1) : text;
    if (s.size() != 6 && s.size() != 8) return std::nullopt;
    for (char c : s) {
        if (!std::isxdigit(static_cast<unsigned char>(c))) return std::nullopt;
    }
    const unsigned long v = std::strtoul(s.c_str(), nullptr, 16);
    if (s.size() == 6) {
        return glm::vec4(float((v >> 16) & 255) / 255.0f, float((v >> 8) & 255) / 255.0f,
                         float(v & 255) / 255.0f, 1.0f);
    }
    return glm::vec4(float((v >> 24) & 255) / 255.0f, float((v >> 16) & 255) / 255.0f,
                     float((v >> 8) & 255) / 255.0f, float(v & 255) / 255.0f);
}

std::optional<evo::EffectAsset> load_for_render(const char* cmd, const std::string& path) {
    try {
        return io::load_effect(path);
    } catch (const io::EffectFileError& e) {
        std::fprintf(stderr, "neatfx %s: %s\n", cmd, e.what());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neatfx %s: %s: %s\n", cmd, path.c_str(), e.what());
    }
    return std::nullopt;
}

void add_view_options(CLI::App& cmd, ViewCliOptions& o) {
    cmd.add_option("--camera", o.camera, "Orbit camera yaw,pitch,dist (degrees, degrees, units; default: auto-framed)");
    cmd.add_option("--seed", o.seed, "Simulation seed (same file + seed = same pixels)")->capture_default_str();
    cmd.add_option("--blend", o.blend, "Override the effect's blend mode")->check(CLI::IsMember({"additive", "alpha"}));
    cmd.add_flag("--trail-ribbon", o.trail_ribbon, "Draw trails as connected ribbons");
}

std::string apply_view_options(const ViewCliOptions& o, const std::string& input, render::FrameOptions& fo) {
    fo.seed = o.seed;
    if (!o.camera.empty()) {
        fo.camera = render::parse_camera_pose(o.camera);
        if (!fo.camera) return render::camera_pose_error("--camera", o.camera);
    }
    if (!o.blend.empty()) fo.style.blend = fx::blend_from_name(o.blend);
    fo.style.trail_ribbon = o.trail_ribbon;
    fo.style.texture_dir = std::filesystem::path(input).parent_path();
    return "";
}

int fail_with(const char* cmd, const std::string& message) {
    std::fprintf(stderr, "neatfx %s: %s\n", cmd, message.c_str());
    return 1;
}

std::string check_output_path(const std::filesystem::path& out) {
    std::error_code ec;
    if (std::filesystem::is_directory(out, ec)) return out.string() + ": is a folder";
    const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : ".";
    if (!std::filesystem::is_directory(dir, ec)) {
        return out.string() + ": folder " + dir.string() + " does not exist";
    }
    if (::access(dir.c_str(), W_OK) != 0) return out.string() + ": folder is not writable";
    return {};
}

void print_warnings(const char* cmd, render::Renderer& renderer) {
    print_warnings(cmd, renderer.take_warnings());
}

void print_warnings(const char* cmd, const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) std::fprintf(stderr, "neatfx %s: warning: %s\n", cmd, w.c_str());
}

exports::Result run_export_with_bars(const exports::Request& request, const fx::CheckedEffect& effect,
                                     std::array<const char*, 3> labels) {
    std::optional<ProgressBar> bar;
    int bar_phase = -1;
    exports::Result result = exports::run_export(request, effect, [&](exports::Phase phase, int done, int total) {
        const int p = int(phase);
        if (p != bar_phase) {
            bar.reset();  // ends the previous phase's line
            bar_phase = p;
            if (labels[size_t(p)] != nullptr && total > 1) bar.emplace(labels[size_t(p)]);
        }
        if (bar) bar->update(done, total);
    });
    return result;
}

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), active_(::isatty(::fileno(stderr)) != 0) {}

ProgressBar::~ProgressBar() {
    if (drawn_) std::fputc('\n', stderr);
}

void ProgressBar::update(int done, int total) {
    if (!active_ || total <= 0) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && drawn_ && now - last_ < std::chrono::milliseconds(50)) return;
    last_ = now;
    drawn_ = true;
    constexpr int kWidth = 30;
    const int filled = int(int64_t(done) * kWidth / total);
    std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d", label_.c_str(), filled,
                 "##############################", kWidth - filled, "", done, total);
    std::fflush(stderr);
}

}  // namespace neatfx::cli
