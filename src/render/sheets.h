// The images built on OffscreenEffect: a sprite-sheet flipbook (with its JSON sidecar) and the
// 3x3 contact sheet of candidates. Exporting an effect to files (PNG, GIF, flipbook, with
// progress and cancellation) is export/export.h, over these.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fx/effect.h"
#include "render/image.h"
#include "render/offscreen.h"

namespace neatfx::render {

struct FlipbookOptions {
    int columns = 8;       ///< frames per row, 1..256
    int rows = 8;          ///< rows, 1..256
    int cell = 128;        ///< cell side, pixels, 1..4096 (the sheet is at most 16384 wide/high)
    double fps = 30.0;     ///< frames per second of the animation, 0 < fps <= 240
    double warmup = 3.0;   ///< seconds simulated before frame 0
    bool loop = false;     ///< cross-fade so that the last frame leads back into the first
};

struct Flipbook {
    Image sheet;  ///< straight alpha, colour bled into transparent pixels
    FlipbookOptions options;
    int frames = 0;         ///< columns * rows
    double duration = 0.0;  ///< frames / fps, seconds
};

/// "" when the options are in range, else what is wrong ("flipbook grid must be ...").
std::string check_flipbook_options(const FlipbookOptions& options);

/// Frame k of a flipbook shows time warmup + k / fps (loop: that frame cross-faded with the one
/// N frames later, weight k / N on the first), rendered at cell x cell on a transparent
/// background, converted to straight alpha and bled, placed left to right then top to bottom.
/// `frame` supplies everything else (seed, camera, style; its size and background are
/// replaced). `progress(done, total)` after each frame; `cancel` is checked before each frame.
/// nullopt with *error on a bad option, a GL failure or a stop request ("cancelled").
std::optional<Flipbook> render_flipbook(const fx::CheckedEffect& effect, FrameOptions frame,
                                        const FlipbookOptions& options, Renderer& renderer,
                                        const std::function<void(int, int)>& progress,
                                        std::string* error, std::stop_token cancel = {});

/// The sidecar: {"image", "grid": {"columns", "rows"}, "cell": {"width", "height"}, "frames",
/// "fps", "duration", "loop", "order": "left-to-right, top-to-bottom", "alpha": "straight"}.
nlohmann::json flipbook_json(const Flipbook& book, const std::string& image_name);

/// One cell of a contact sheet: its picture and caption lines (drawn under it).
struct SheetCell {
    Image image;
    std::vector<std::string> caption;
};

/// Cells (all the same size) in a grid of `columns`, each with `caption_lines` lines of text
/// under it, `gap` pixels between cells, on an opaque background.
Image contact_sheet(std::span<const SheetCell> cells, int columns, int caption_lines, int gap,
                    std::array<uint8_t, 4> background);

}  // namespace neatfx::render
