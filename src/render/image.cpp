#include "render/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "io/atomic_write.h"

// Debian's libstb ships the implementations in -lstb: include the declarations only.
#include <stb_image.h>
#include <stb_image_write.h>

namespace neatfx::render {

Image::Image(int w, int h, uint8_t r, uint8_t g, uint8_t b, uint8_t a)
    : width(std::max(w, 0)), height(std::max(h, 0)) {
    rgba.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < rgba.size(); i += 4) {
        rgba[i] = r;
        rgba[i + 1] = g;
        rgba[i + 2] = b;
        rgba[i + 3] = a;
    }
}

std::optional<std::string> encode_png(const Image& image) {
    if (image.empty()) return std::nullopt;
    std::string bytes;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
    };
    if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4)) {
        return std::nullopt;
    }
    return bytes;
}

std::string write_png(const std::filesystem::path& path, const Image& image) {
    if (image.empty()) return path.string() + ": cannot write an empty image";
    const std::optional<std::string> bytes = encode_png(image);
    if (!bytes) return path.string() + ": cannot encode the PNG (out of memory?)";
    return io::write_file_atomic(path, *bytes);
}

std::optional<Image> read_image(const std::filesystem::path& path, std::string* error, size_t max_pixels) {
    int w = 0, h = 0, channels = 0;
    if (max_pixels > 0 && stbi_info(path.string().c_str(), &w, &h, &channels) != 0 &&
        size_t(w) * size_t(h) > max_pixels) {
        if (error != nullptr)
            *error = path.string() + ": " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels is more than the " + std::to_string(max_pixels) + " allowed";
        return std::nullopt;
    }
    stbi_uc* data = stbi_load(path.string().c_str(), &w, &h, &channels, 4);
    if (data == nullptr) {
        if (error != nullptr) {
            const char* why = stbi_failure_reason();
            *error = path.string() + ": " + (why ? why : "cannot read the image");
        }
        return std::nullopt;
    }
    Image image;
    image.width = w;
    image.height = h;
    image.rgba.assign(data, data + size_t(w) * h * 4);
    stbi_image_free(data);
    return image;
}

void unpremultiply(Image& image) {
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        const int a = image.rgba[i + 3];
        for (int c = 0; c < 3; ++c) {
            const int v = image.rgba[i + c];
            image.rgba[i + c] = a == 0 ? 0 : static_cast<uint8_t>(std::min(255, (v * 255 + a / 2) / a));
        }
    }
}

void premultiply(Image& image) {
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        const int a = image.rgba[i + 3];
        for (int c = 0; c < 3; ++c) {
            image.rgba[i + c] = static_cast<uint8_t>((image.rgba[i + c] * a + 127) / 255);
        }
    }
}

void bleed_into_transparent(Image& image, int passes) {
    const int w = image.width, h = image.height;
    if (w <= 0 || h <= 0) return;
    std::vector<uint8_t> known(size_t(w) * h);
    for (size_t p = 0; p < known.size(); ++p) known[p] = image.rgba[p * 4 + 3] != 0;
    std::vector<uint32_t> frontier;
    for (int pass = 0; pass < passes; ++pass) {
        frontier.clear();
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                if (known[size_t(y) * w + x]) continue;
                int sum[3] = {0, 0, 0}, n = 0;
                for (int dy = -1; dy <= 1; ++dy) {
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                        if (!known[size_t(ny) * w + nx]) continue;
                        const uint8_t* q = image.pixel(nx, ny);
                        sum[0] += q[0];
                        sum[1] += q[1];
                        sum[2] += q[2];
                        ++n;
                    }
                }
                if (n == 0) continue;
                uint8_t* p = image.pixel(x, y);
                for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
                frontier.push_back(static_cast<uint32_t>(size_t(y) * w + x));
            }
        }
        if (frontier.empty()) break;
        for (uint32_t p : frontier) known[p] = 1;  // after the pass: rings grow one at a time
    }
}

void blit(Image& dst, const Image& src, int x, int y) {
    for (int sy = 0; sy < src.height; ++sy) {
        const int dy = y + sy;
        if (dy < 0 || dy >= dst.height) continue;
        const int x0 = std::max(0, -x), x1 = std::min(src.width, dst.width - x);
        if (x1 <= x0) continue;
        std::copy(src.pixel(x0, sy), src.pixel(x0, sy) + size_t(x1 - x0) * 4, dst.pixel(x + x0, dy));
    }
}

ImageDiff compare_images(const Image& a, const Image& b) {
    ImageDiff d;
    if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) {
        d.max = 255;
        d.mean = 255.0;
        d.differing = 1.0;
        return d;
    }
    uint64_t sum = 0, differing = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        int pixel_max = 0;
        for (int c = 0; c < 4; ++c) {
            const int diff = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
            sum += diff;
            pixel_max = std::max(pixel_max, diff);
        }
        d.max = std::max(d.max, pixel_max);
        differing += pixel_max > 8;
    }
    const size_t pixels = a.rgba.size() / 4;
    d.mean = pixels ? double(sum) / double(a.rgba.size()) : 0.0;
    d.differing = pixels ? double(differing) / double(pixels) : 0.0;
    return d;
}

double mean_brightness(const Image& image) {
    if (image.rgba.empty()) return 0.0;
    uint64_t sum = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        sum += image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2];
    }
    return double(sum) / 3.0 / double(image.rgba.size() / 4);
}

}  // namespace neatfx::render
