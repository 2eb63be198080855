// One export of an effect to files: a still PNG, an animated GIF or a flipbook (sprite sheet PNG
// + JSON sidecar). It renders on the calling thread in a headless GL context of its own, so it
// can run on a worker thread while a window draws; it reports progress by phase, stops between
// frames when asked, and writes every file through io::write_file_atomic, only at the end.
#pragma once

#include <filesystem>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "fx/effect.h"
#include "render/offscreen.h"
#include "render/sheets.h"

namespace neatfx::exports {

enum class Kind { Png, Gif, Flipbook };

/// The phases of an export, in the order they run.
enum class Phase {
    Rendering,  ///< counts frames drawn (a flipbook's cells)
    Encoding,   ///< counts GIF frames encoded; a PNG or sheet is one image
    Writing,    ///< counts files written (a flipbook: the sheet, then the sidecar)
};

/// "PNG", "GIF", "flipbook".
const char* kind_name(Kind kind);
/// "rendering", "encoding", "writing".
const char* phase_name(Phase phase);

struct Request {
    Kind kind = Kind::Png;
    /// The PNG, the GIF or the flipbook's sheet (a PNG); a flipbook's sidecar goes beside it
    /// (sidecar_path). Its folder must exist.
    std::filesystem::path output;
    /// Seed, camera, background, style, MSAA; width x height (pixels) is the PNG's or GIF's
    /// size. A flipbook renders cell x cell on a transparent background instead.
    render::FrameOptions frame;
    int frames = 60;  ///< GIF frames, 1..10000 (a PNG is 1; a flipbook columns * rows)
    /// The flipbook's grid, cell, fps, warm-up and loop (render/sheets.h). Its fps and warmup
    /// are also the GIF's (fps in (0, 50] there) and its warmup the PNG's (seconds simulated
    /// before the first frame, 0..3600); a PNG or GIF ignores the grid, cell and loop.
    render::FlipbookOptions flipbook;
    /// Names the effect in messages about it ("fire.neatfx: effect cannot run: ..."); "" none.
    std::string effect_name;
};

/// `sheet` with the extension .json: where a flipbook's sidecar is written.
std::filesystem::path sidecar_path(const std::filesystem::path& sheet);

/// Frames the request renders: 1 (PNG), frames (GIF), columns * rows (flipbook).
int frame_count(const Request& request);

/// "" when the request can run (sizes, counts, fps, warm-up in range; a GIF's frames fit in
/// 2 GiB of memory), else what is wrong. run_export checks it first.
std::string check_request(const Request& request);

/// Called as the export advances: `done` of `total` in `phase`. Each phase starts with
/// (phase, 0, total) and, unless the export stops early, ends with (phase, total, total), done
/// rising by one; the phases come in the order of Phase. A 48-frame GIF: rendering 0..48 / 48, encoding 0..48 / 48, writing
/// 0..1 / 1. Called on the thread that runs the export.
using ProgressFn = std::function<void(Phase phase, int done, int total)>;

/// "rendering frame 22 / 48", "encoding the sheet", "writing file 1 / 2" and the like.
std::string progress_text(Kind kind, Phase phase, int done, int total);

struct Result {
    std::string error;   ///< "" unless the export failed
    bool cancelled = false;  ///< stopped on request before writing: nothing was written
    std::vector<std::string> warnings;  ///< the renderer's (e.g. a texture fell back to the glow)
    bool ok() const { return error.empty() && !cancelled; }
};

/// Runs the export on the calling thread: creates a headless GL context (made current here;
/// the thread has no current context afterwards, so call it on a thread of its own, or make
/// yours current again) and a renderer, renders every frame into memory, encodes, then writes
/// the files (atomically, mode 0666 less the umask). `cancel` is checked before every frame
/// rendered or encoded; a stop request before the Writing phase ends the export with
/// cancelled = true and no file touched (an old file at the path stays as it was). Once writing
/// has begun the export completes. A failed write leaves no partial file (a flipbook whose
/// sidecar then fails keeps its new sheet; the error names the sidecar).
Result run_export(const Request& request, const fx::CheckedEffect& effect, const ProgressFn& progress = {},
                  std::stop_token cancel = {});

}  // namespace neatfx::exports
