// The flipbook (frames rendered at their times, cross-faded when looping, bled, placed on one
// sheet; its JSON sidecar) and the captioned contact sheet of render/sheets.h.
#include "render/sheets.h"

#include <algorithm>
#include <cmath>

#include "render/text.h"

namespace neatfx::render {

namespace {

// a = a * wa + b * (1 - wa), per byte (premultiplied pixels).
void cross_fade(Image& a, const Image& b, double wa) {
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        a.rgba[i] = uint8_t(std::lround(a.rgba[i] * wa + b.rgba[i] * (1.0 - wa)));
    }
}

}  // namespace

std::string check_flipbook_options(const FlipbookOptions& o) {
    if (o.columns < 1 || o.rows < 1 || o.columns > 256 || o.rows > 256) {
        return "flipbook grid must be 1..256 by 1..256";
    }
    if (o.cell < 1 || o.cell > 4096 || o.cell * o.columns > 16384 || o.cell * o.rows > 16384) {
        return "flipbook cell must be 1..4096 pixels and the sheet at most 16384 per side";
    }
    if (!(o.fps > 0.0) || o.fps > 240.0) return "flipbook fps must be in (0, 240]";
    if (!(o.warmup >= 0.0) || o.warmup > 3600.0) return "warm-up must be 0..3600 s";
    return {};
}

std::optional<Flipbook> render_flipbook(const fx::CheckedEffect& effect, FrameOptions frame,
                                        const FlipbookOptions& o, Renderer& renderer,
                                        const std::function<void(int, int)>& progress,
                                        std::string* error, std::stop_token cancel) {
    auto fail = [&](std::string m) -> std::optional<Flipbook> {
        if (error != nullptr) *error = std::move(m);
        return std::nullopt;
    };
    if (std::string bad = check_flipbook_options(o); !bad.empty()) return fail(std::move(bad));
    frame.width = frame.height = o.cell;
    frame.background = glm::vec4(0.0f);
    auto view = OffscreenEffect::create(effect, frame, renderer, error);
    if (!view) return std::nullopt;
    std::optional<OffscreenEffect> later;  // loop: the frames N later
    const int n = o.columns * o.rows;
    if (o.loop) {
        later = OffscreenEffect::create(effect, frame, renderer, error);
        if (!later) return std::nullopt;
    }
    Flipbook book;
    book.options = o;
    book.frames = n;
    book.duration = n / o.fps;
    book.sheet = Image(o.columns * o.cell, o.rows * o.cell);
    for (int k = 0; k < n; ++k) {
        if (cancel.stop_requested()) return fail("cancelled");
        Image cell = view->frame_at(o.warmup + k / o.fps);
        if (later) cross_fade(cell, later->frame_at(o.warmup + (k + n) / o.fps), double(k) / n);
        unpremultiply(cell);
        bleed_into_transparent(cell, o.cell);
        blit(book.sheet, cell, (k % o.columns) * o.cell, (k / o.columns) * o.cell);
        if (progress) progress(k + 1, n);
    }
    return book;
}

nlohmann::json flipbook_json(const Flipbook& book, const std::string& image_name) {
    const FlipbookOptions& o = book.options;
    return {{"image", image_name},
            {"grid", {{"columns", o.columns}, {"rows", o.rows}}},
            {"cell", {{"width", o.cell}, {"height", o.cell}}},
            {"frames", book.frames},
            {"fps", o.fps},
            {"duration", book.duration},
            {"loop", o.loop},
            {"order", "left-to-right, top-to-bottom"},
            {"alpha", "straight"}};
}

Image contact_sheet(std::span<const SheetCell> cells, int columns, int caption_lines, int gap,
                    std::array<uint8_t, 4> background) {
    if (cells.empty() || columns < 1) return {};
    const int cw = cells[0].image.width, ch = cells[0].image.height;
    const int scale = cw >= 320 ? 2 : 1;
    const int caption_h = caption_lines * text_line_height(scale) + 6;
    const int rows = (int(cells.size()) + columns - 1) / columns;
    const int w = columns * cw + (columns + 1) * gap;
    const int h = rows * (ch + caption_h) + (rows + 1) * gap;
    Image sheet(w, h, background[0], background[1], background[2], background[3]);
    for (size_t i = 0; i < cells.size(); ++i) {
        const int x = gap + int(i % size_t(columns)) * (cw + gap);
        const int y = gap + int(i / size_t(columns)) * (ch + caption_h + gap);
        blit(sheet, cells[i].image, x, y);
        int ty = y + ch + 4;
        for (size_t l = 0; l < cells[i].caption.size() && int(l) < caption_lines; ++l) {
            std::string line = cells[i].caption[l];
            while (!line.empty() && text_width(line, scale) > cw) line.pop_back();  // clip
            const std::array<uint8_t, 4> colour =
                l == 0 ? std::array<uint8_t, 4>{235, 235, 240, 255}
                       : std::array<uint8_t, 4>{160, 165, 180, 255};
            draw_text(sheet, x + 2, ty, line, scale, colour);
            ty += text_line_height(scale);
        }
    }
    return sheet;
}

}  // namespace neatfx::render
