#include "render/texture.h"

#include <algorithm>
#include <cmath>
#include <system_error>
#include <utility>

#include <epoxy/gl.h>

namespace neatfx::render {

Image glow_image(int size) {
    size = std::clamp(size, 2, 4096);
    Image image(size, size, 255, 255, 255, 0);
    const double half = size / 2.0;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const double dx = (x + 0.5 - half) / half, dy = (y + 0.5 - half) / half;
            const double r = std::sqrt(dx * dx + dy * dy);  // 0 centre .. 1 edge
            if (r >= 1.0) continue;
            // A wide gaussian halo plus a tight hot core, windowed to reach 0 at r = 1.
            const double halo = std::exp(-r * r * 3.5);
            const double core = std::exp(-r * r * 40.0);
            const double window = (1.0 - r * r) * (1.0 - r * r);
            const double a = std::min(1.0, (0.6 * halo + 0.4 * core) * window);
            image.pixel(x, y)[3] = static_cast<uint8_t>(std::lround(a * 255.0));
        }
    }
    return image;
}

Image load_texture_image(const std::filesystem::path& path, std::string* warning) {
    if (path.empty()) return glow_image();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        if (warning != nullptr) {
            *warning = "texture " + path.string() + " not found; using the built-in glow";
        }
        return glow_image();
    }
    std::string error;
    auto image = read_image(path, &error);
    if (!image || image->width > 8192 || image->height > 8192) {
        if (warning != nullptr) {
            *warning = "texture " + (image ? path.string() + ": larger than 8192 pixels" : error) +
                       "; using the built-in glow";
        }
        return glow_image();
    }
    return std::move(*image);
}

Texture::Texture(const Image& image) : width_(image.width), height_(image.height) {
    Image pre = image;
    premultiply(pre);
    glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, pre.width, pre.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 pre.rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
}

Texture::Texture(Texture&& other) noexcept
    : id_(std::exchange(other.id_, 0u)), width_(other.width_), height_(other.height_) {}

Texture& Texture::operator=(Texture&& other) noexcept {
    if (this != &other) {
        if (id_ != 0) glDeleteTextures(1, &id_);
        id_ = std::exchange(other.id_, 0u);
        width_ = other.width_;
        height_ = other.height_;
    }
    return *this;
}

Texture::~Texture() {
    if (id_ != 0) glDeleteTextures(1, &id_);
}

}  // namespace neatfx::render
