// A texture the editor renders a candidate into and shows with ImGui::Image: one RGBA8 colour
// texture behind a framebuffer object, resized to the panel it fills. Also the read-back of the
// window's own framebuffer for --test-capture. Uses epoxy; needs the window's GL context current.
#pragma once

#include "render/image.h"

namespace neatfx::app {

class GlTarget {
public:
    GlTarget() = default;
    GlTarget(GlTarget&& other) noexcept;
    GlTarget& operator=(GlTarget&& other) noexcept;
    GlTarget(const GlTarget&) = delete;
    GlTarget& operator=(const GlTarget&) = delete;
    ~GlTarget();

    /// (Re)makes the texture when the size changed (pixels, clamped to 1..4096); false on a GL
    /// failure (incomplete framebuffer).
    bool ensure(int width, int height);
    /// Binds the framebuffer and sets the viewport to its size.
    void bind() const;
    /// Back to the window's framebuffer.
    static void unbind();

    unsigned texture() const { return texture_; }  ///< GL texture name (for ImTextureID)
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void release() noexcept;
    unsigned fbo_ = 0, texture_ = 0;
    int width_ = 0, height_ = 0;
};

/// The window's default framebuffer (back buffer, before the swap), top row first, alpha 255.
render::Image read_window_pixels(int width, int height);

}  // namespace neatfx::app
