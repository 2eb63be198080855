// RGBA8 images in memory, top row first, and the pixel operations the exports need: PNG read,
// encode and atomic write (stb_image / stb_image_write), premultiplied <-> straight alpha, colour bleeding
// into transparent pixels, copying one image into another, and difference statistics for the
// golden-image tests.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace neatfx::render {

/// 8-bit RGBA, rows top to bottom, 4 bytes per pixel, no padding.
struct Image {
    int width = 0;   ///< pixels
    int height = 0;  ///< pixels
    std::vector<uint8_t> rgba;  ///< width * height * 4 bytes

    Image() = default;
    /// A width x height image filled with (r, g, b, a).
    Image(int w, int h, uint8_t r = 0, uint8_t g = 0, uint8_t b = 0, uint8_t a = 0);

    bool empty() const { return width <= 0 || height <= 0; }
    uint8_t* pixel(int x, int y) { return rgba.data() + (size_t(y) * width + x) * 4; }
    const uint8_t* pixel(int x, int y) const { return rgba.data() + (size_t(y) * width + x) * 4; }
};

/// The PNG file's bytes for `image` (stb_image_write, in memory); nullopt for an empty image.
std::optional<std::string> encode_png(const Image& image);

/// Writes `image` as a PNG through io::write_file_atomic (the old file stays intact on
/// failure; the mode is 0666 less the umask). Returns "" on success, else a message naming the
/// path.
std::string write_png(const std::filesystem::path& path, const Image& image);

/// Reads a PNG (or any format stb_image knows) as RGBA8; nullopt with *error set on failure.
/// With `max_pixels` > 0, an image of more pixels is refused from its header, before decoding.
std::optional<Image> read_image(const std::filesystem::path& path, std::string* error = nullptr,
                                size_t max_pixels = 0);

/// Premultiplied-alpha pixels to straight alpha in place: rgb = min(255, rgb * 255 / a); fully
/// transparent pixels get rgb 0 (bleed_into_transparent fills them afterwards).
void unpremultiply(Image& image);

/// Straight alpha to premultiplied in place: rgb = rgb * a / 255 (rounded).
void premultiply(Image& image);

/// Fills the colour of fully transparent pixels (alpha 0) with the average colour of their
/// nearest opaque-ish neighbours (repeated 3x3 dilation, at most `passes` rings), so a texture
/// filter or mipmap never pulls black into visible edges. Alpha is left as it is.
void bleed_into_transparent(Image& image, int passes = 16);

/// Copies `src` into `dst` with its top-left corner at (x, y) (clipped), replacing pixels.
void blit(Image& dst, const Image& src, int x, int y);

/// How far apart two images are (same size required, else max = 255 and mean = 255).
struct ImageDiff {
    int max = 0;         ///< largest per-channel difference of any pixel, 0..255
    double mean = 0.0;   ///< mean absolute per-channel difference over every channel, 0..255
    double differing = 0.0;  ///< fraction of pixels with any channel differing by more than 8
};
ImageDiff compare_images(const Image& a, const Image& b);

/// Mean of (r + g + b) / 3 over all pixels, 0..255: how much light an image holds.
double mean_brightness(const Image& image);

}  // namespace neatfx::render
