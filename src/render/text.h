// Captions drawn straight into an Image on the CPU with stb_easy_font's built-in vector glyphs
// (ASCII 32..126; other bytes draw as '?'), scaled by an integer factor. No GL needed.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "render/image.h"

namespace neatfx::render {

/// Line height of text at `scale`, pixels (glyphs plus line gap).
int text_line_height(int scale = 1);
/// Width of `text` at `scale`, pixels.
int text_width(std::string_view text, int scale = 1);
/// Draws `text` with its top-left corner at (x, y) pixels in `colour` (straight RGBA, blended
/// over the image by its alpha), clipped to the image.
void draw_text(Image& image, int x, int y, std::string_view text, int scale,
               std::array<uint8_t, 4> colour);

}  // namespace neatfx::render
