/// Export of the selected candidate through the renderer, offscreen in the window's context
/// (toolbar.h): a PNG after a warm-up, an animated GIF, or a flipbook sprite sheet + sidecar.
#include <fstream>
#include <system_error>
#include <vector>

#include "app/app.h"
#include "render/exports.h"
#include "render/gif.h"
#include "render/image.h"
#include "render/offscreen.h"

#include <epoxy/gl.h>

namespace neatfx::app {

namespace {

/// Simulated seconds before the first exported frame (as the CLI's --warmup default).
constexpr double kExportWarmup = 3.0;

}  // namespace

std::string run_export(App& app, const ExportJob& job, const std::function<void(int, int)>& progress) {
    if (!app.renderer) return "no renderer";
    const fx::CheckedEffect& effect = app.session.candidate(job.slot).effect;
    const std::filesystem::path out(job.path);
    std::error_code ec;
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
    render::FrameOptions fo;
    fo.width = fo.height = std::clamp(job.size, 16, 4096);
    fo.background = app.background;
    std::string err;
    std::string result;
    if (job.kind == ExportKind::Flipbook) {
        render::FlipbookOptions fb;
        fb.cell = std::clamp(job.size, 16, 512);
        fb.warmup = kExportWarmup;
        auto book = render::render_flipbook(effect, fo, fb, *app.renderer, progress, &err);
        if (!book) {
            result = err;
        } else if (std::string e = render::write_png(out, book->sheet); !e.empty()) {
            result = e;
        } else {
            std::filesystem::path json_path = out;
            json_path.replace_extension(".json");
            std::ofstream json(json_path);
            json << render::flipbook_json(*book, out.filename().string()).dump(2) << '\n';
            if (!json) result = json_path.string() + ": cannot write the sidecar";
        }
    } else {
        auto fx_view = render::OffscreenEffect::create(effect, fo, *app.renderer, &err);
        if (!fx_view) {
            result = err;
        } else if (job.kind == ExportKind::Png) {
            progress(0, 1);
            result = render::write_png(out, fx_view->frame_at(kExportWarmup));
            progress(1, 1);
        } else {
            const int frames = std::clamp(job.frames, 1, 1000);
            const double fps = std::clamp(static_cast<double>(job.fps), 1.0, render::kMaxGifFps);
            std::vector<render::Image> images;
            images.reserve(static_cast<size_t>(frames));
            // Rendering is the first half of the bar, encoding the second.
            for (int k = 0; k < frames; ++k) {
                images.push_back(fx_view->frame_at(kExportWarmup + k / fps));
                progress(k + 1, 2 * frames);
            }
            result = render::write_gif(out, images, fps, [&](int d, int t) { progress(frames + d * frames / std::max(t, 1), 2 * frames); });
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (const std::string& w : app.renderer->take_warnings()) app.error(w);
    return result;
}

}  // namespace neatfx::app
