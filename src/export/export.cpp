// The export module (export/export.h): headless context, the frame loops of the three kinds,
// encoding in memory, then the atomic writes.
#include "export/export.h"

#include <cstdio>
#include <optional>
#include <utility>

#include "io/atomic_write.h"
#include "render/gif.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/render_target.h"
#include "render/renderer.h"
#include "render/sheets.h"

namespace neatfx::exports {

namespace {

/// Largest memory the frames of a GIF may take before encoding, bytes.
constexpr double kMaxGifFrameBytes = 2.0 * (1u << 30);

/// What the frame loops produce before anything is written: each file's path and bytes.
struct Encoded {
    std::vector<std::pair<std::filesystem::path, std::string>> files;
};

/// Calls the progress callback when there is one.
struct Reporter {
    const ProgressFn& fn;
    void operator()(Phase phase, int done, int total) const {
        if (fn) fn(phase, done, total);
    }
};

std::string effect_message(const Request& r, const std::string& message) {
    return r.effect_name.empty() ? message : r.effect_name + ": " + message;
}

/// The still: one frame after the warm-up, encoded.
std::string export_png(const Request& r, const fx::CheckedEffect& effect, render::Renderer& renderer,
                       const Reporter& report, std::stop_token cancel, Encoded& out) {
    std::string error;
    auto view = render::OffscreenEffect::create(effect, r.frame, renderer, &error);
    if (!view) return effect_message(r, error);
    report(Phase::Rendering, 0, 1);
    if (cancel.stop_requested()) return {};
    const render::Image image = view->frame_at(r.flipbook.warmup);
    report(Phase::Rendering, 1, 1);
    report(Phase::Encoding, 0, 1);
    auto bytes = render::encode_png(image);
    if (!bytes) return r.output.string() + ": cannot encode the PNG";
    report(Phase::Encoding, 1, 1);
    out.files.emplace_back(r.output, std::move(*bytes));
    return {};
}

/// The animation: frame k at warmup + k / fps, then one palette and the encoding.
std::string export_gif(const Request& r, const fx::CheckedEffect& effect, render::Renderer& renderer,
                       const Reporter& report, std::stop_token cancel, Encoded& out) {
    std::string error;
    auto view = render::OffscreenEffect::create(effect, r.frame, renderer, &error);
    if (!view) return effect_message(r, error);
    std::vector<render::Image> images;
    images.reserve(size_t(r.frames));
    report(Phase::Rendering, 0, r.frames);
    for (int k = 0; k < r.frames; ++k) {
        if (cancel.stop_requested()) return {};
        images.push_back(view->frame_at(r.flipbook.warmup + k / r.flipbook.fps));
        report(Phase::Rendering, k + 1, r.frames);
    }
    report(Phase::Encoding, 0, r.frames);
    auto bytes = render::encode_gif(images, r.flipbook.fps, &error,
                                    [&](int d, int t) { report(Phase::Encoding, d, t); }, cancel);
    if (!bytes) return cancel.stop_requested() ? std::string() : r.output.string() + ": " + error;
    out.files.emplace_back(r.output, std::move(*bytes));
    return {};
}

/// The sprite sheet and its sidecar.
std::string export_flipbook(const Request& r, const fx::CheckedEffect& effect, render::Renderer& renderer,
                            const Reporter& report, std::stop_token cancel, Encoded& out) {
    const int n = frame_count(r);
    report(Phase::Rendering, 0, n);
    std::string error;
    auto book = render::render_flipbook(effect, r.frame, r.flipbook, renderer,
                                        [&](int d, int t) { report(Phase::Rendering, d, t); },
                                        &error, cancel);
    if (!book) return cancel.stop_requested() ? std::string() : effect_message(r, error);
    report(Phase::Encoding, 0, 1);
    auto sheet = render::encode_png(book->sheet);
    if (!sheet) return r.output.string() + ": cannot encode the sheet";
    report(Phase::Encoding, 1, 1);
    out.files.emplace_back(r.output, std::move(*sheet));
    out.files.emplace_back(sidecar_path(r.output),
                           render::flipbook_json(*book, r.output.filename().string()).dump(2) + "\n");
    return {};
}

}  // namespace

const char* kind_name(Kind kind) {
    switch (kind) {
        case Kind::Png: return "PNG";
        case Kind::Gif: return "GIF";
        case Kind::Flipbook: return "flipbook";
    }
    return "?";
}

const char* phase_name(Phase phase) {
    switch (phase) {
        case Phase::Rendering: return "rendering";
        case Phase::Encoding: return "encoding";
        case Phase::Writing: return "writing";
    }
    return "?";
}

std::filesystem::path sidecar_path(const std::filesystem::path& sheet) {
    std::filesystem::path json = sheet;
    json.replace_extension(".json");
    return json;
}

int frame_count(const Request& r) {
    switch (r.kind) {
        case Kind::Png: return 1;
        case Kind::Gif: return r.frames;
        case Kind::Flipbook: return r.flipbook.columns * r.flipbook.rows;
    }
    return 0;
}

std::string check_request(const Request& r) {
    if (r.output.empty() || !r.output.has_filename()) return "no output file named";
    if (r.kind == Kind::Flipbook) {
        if (sidecar_path(r.output) == r.output) return r.output.string() + ": the sheet must not end in .json";
        return render::check_flipbook_options(r.flipbook);
    }
    const int w = r.frame.width, h = r.frame.height;
    if (w < 1 || h < 1 || w > render::kMaxTargetSide || h > render::kMaxTargetSide) {
        return "image size must be 1..8192 by 1..8192 pixels";
    }
    if (!(r.flipbook.warmup >= 0.0) || r.flipbook.warmup > 3600.0) return "warm-up must be 0..3600 s";
    if (r.kind == Kind::Gif) {
        if (r.frames < 1 || r.frames > 10000) return "a GIF has 1..10000 frames";
        if (!(r.flipbook.fps > 0.0) || r.flipbook.fps > render::kMaxGifFps) return "GIF fps must be in (0, 50]";
        if (double(w) * h * 4.0 * r.frames > kMaxGifFrameBytes) {
            return "the GIF's frames would need more than 2 GiB; use fewer frames or a smaller size";
        }
    }
    return {};
}

std::string progress_text(Kind kind, Phase phase, int done, int total) {
    char text[96];
    if (phase == Phase::Rendering) {
        std::snprintf(text, sizeof text, "rendering frame %d / %d", done, total);
    } else if (phase == Phase::Writing) {
        std::snprintf(text, sizeof text, "writing file %d / %d", done, total);
    } else if (kind == Kind::Gif) {
        std::snprintf(text, sizeof text, "encoding frame %d / %d", done, total);
    } else {
        std::snprintf(text, sizeof text, "encoding the %s", kind == Kind::Flipbook ? "sheet" : "PNG");
    }
    return text;
}

Result run_export(const Request& request, const fx::CheckedEffect& effect, const ProgressFn& progress,
                  std::stop_token cancel) {
    Result result;
    if (result.error = check_request(request); !result.error.empty()) return result;
    const Reporter report{progress};
    Encoded encoded;
    {
        std::string error;
        auto context = render::create_headless_context(&error);
        if (!context) {
            result.error = error;
            return result;
        }
        auto renderer = render::Renderer::create(&error);
        if (!renderer) {
            result.error = "renderer: " + error;
            return result;
        }
        switch (request.kind) {
            case Kind::Png: result.error = export_png(request, effect, *renderer, report, cancel, encoded); break;
            case Kind::Gif: result.error = export_gif(request, effect, *renderer, report, cancel, encoded); break;
            case Kind::Flipbook:
                result.error = export_flipbook(request, effect, *renderer, report, cancel, encoded);
                break;
        }
        result.warnings = renderer->take_warnings();
    }  // the GL objects, then the context, go before the disk is touched
    if (!result.error.empty()) return result;
    if (cancel.stop_requested()) {
        result.cancelled = true;
        return result;
    }
    const int files = int(encoded.files.size());
    report(Phase::Writing, 0, files);
    for (int i = 0; i < files; ++i) {
        const auto& [path, bytes] = encoded.files[size_t(i)];
        if (result.error = io::write_file_atomic(path, bytes); !result.error.empty()) return result;
        report(Phase::Writing, i + 1, files);
    }
    return result;
}

}  // namespace neatfx::exports
