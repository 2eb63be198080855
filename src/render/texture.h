// Particle textures: the built-in procedural soft glow (no file needed) and PNG files through
// stb_image; a missing or broken file falls back to the glow and says so. On the GPU textures
// are stored premultiplied (rgb * a), mipmapped and clamped, so filtering never darkens edges.
#pragma once

#include <filesystem>
#include <string>

#include "render/image.h"

namespace neatfx::render {

/// The default particle texture, size x size pixels (straight alpha): white, alpha a soft
/// radial falloff (a bright core inside a wide gaussian halo) reaching exactly 0 at the edge
/// of the inscribed circle.
Image glow_image(int size = 128);

/// The image at `path`, or glow_image() when path is empty. When the file is missing or not a
/// readable image, returns glow_image() and sets *warning (if not null) to a message naming
/// the file; otherwise *warning is left untouched.
Image load_texture_image(const std::filesystem::path& path, std::string* warning = nullptr);

/// A GL 2D texture (RGBA8, premultiplied, mipmapped, clamp to edge). Move-only; needs a
/// current context for its whole life.
class Texture {
public:
    Texture() = default;
    /// Uploads `image` (straight alpha; premultiplied on the way).
    explicit Texture(const Image& image);
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;
    ~Texture();

    unsigned id() const { return id_; }
    int width() const { return width_; }    ///< pixels
    int height() const { return height_; }  ///< pixels

private:
    unsigned id_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace neatfx::render
