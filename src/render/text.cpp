#include "render/text.h"

#include <algorithm>
#include <string>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wconversion"
#endif
#include <stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace neatfx::render {

namespace {

std::string printable(std::string_view text) {
    std::string s(text);
    for (char& c : s) {
        if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    }
    return s;
}

}  // namespace

int text_line_height(int scale) { return 10 * std::max(scale, 1); }

int text_width(std::string_view text, int scale) {
    std::string s = printable(text);
    return stb_easy_font_width(s.data()) * std::max(scale, 1);
}

void draw_text(Image& image, int x, int y, std::string_view text, int scale,
               std::array<uint8_t, 4> colour) {
    scale = std::max(scale, 1);
    std::string s = printable(text);
    struct Vertex {
        float x, y, z;
        unsigned char c[4];
    };
    std::vector<Vertex> quads(s.size() * 80 + 4);  // stb needs about 270 bytes per character
    const int n = stb_easy_font_print(0, 0, s.data(), nullptr, quads.data(),
                                      int(quads.size() * sizeof(Vertex)));
    const int a = colour[3];
    for (int q = 0; q < n; ++q) {
        const Vertex& v0 = quads[size_t(q) * 4];
        const Vertex& v2 = quads[size_t(q) * 4 + 2];
        const int x0 = x + int(v0.x * scale), y0 = y + int(v0.y * scale);
        const int x1 = x + int(v2.x * scale), y1 = y + int(v2.y * scale);
        for (int py = std::max(y0, 0); py < std::min(y1, image.height); ++py) {
            for (int px = std::max(x0, 0); px < std::min(x1, image.width); ++px) {
                uint8_t* p = image.pixel(px, py);
                for (int c = 0; c < 3; ++c) p[c] = uint8_t((colour[size_t(c)] * a + p[c] * (255 - a)) / 255);
                p[3] = uint8_t(std::max<int>(p[3], a));
            }
        }
    }
}

}  // namespace neatfx::render
