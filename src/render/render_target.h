// An offscreen framebuffer of W x H RGBA8 pixels (optionally multisampled, resolved on read),
// the headless context's stand-in for a window, read back into memory top row first; the
// editor draws each cell into one and shows its texture. Also the read-back of a window's own
// framebuffer.
#pragma once

#include <optional>
#include <string>

#include "render/image.h"

namespace neatfx::render {

/// Largest side accepted by RenderTarget::create and the CLI's --size, pixels (the GL limit
/// may be lower; create reports it).
inline constexpr int kMaxTargetSide = 8192;

class RenderTarget {
public:
    /// A width x height target (1..kMaxTargetSide and the GL limit) with `samples` MSAA samples
    /// (0 or 1 = none; clamped to GL_MAX_SAMPLES). nullopt with *error when it cannot be made.
    /// Needs a current GL context for its whole life.
    static std::optional<RenderTarget> create(int width, int height, int samples = 4,
                                              std::string* error = nullptr);

    /// An empty single-sampled target (0 x 0, no GL objects yet): resize makes its buffers.
    RenderTarget() = default;
    RenderTarget(RenderTarget&& other) noexcept;
    RenderTarget& operator=(RenderTarget&& other) noexcept;
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;
    ~RenderTarget();

    /// Remakes the buffers at width x height (the range of create) unless they are that size
    /// already; the samples stay. false with *error when they cannot be made (the target is then
    /// empty).
    bool resize(int width, int height, std::string* error = nullptr);
    /// Binds the target for drawing and sets the viewport to its full size.
    void bind() const;
    /// Binds the default framebuffer (the window's, where there is one) again.
    static void unbind();
    /// Multisampled: copies the samples into the single-sampled texture(); else nothing.
    void resolve() const;
    /// The GL texture holding the picture (an ImTextureID for ImGui::Image): the target's own
    /// colour texture, or its resolved copy when multisampled (after resolve()). 0 when empty.
    unsigned texture() const { return samples_ > 1 ? resolve_colour_ : colour_; }
    /// Resolves (when multisampled) and reads the pixels: RGBA8, top row first, as drawn
    /// (premultiplied colour when the renderer's blending produced it).
    Image read() const;

    int width() const { return width_; }    ///< pixels
    int height() const { return height_; }  ///< pixels
    int samples() const { return samples_; }

private:
    void release() noexcept;

    int width_ = 0, height_ = 0, samples_ = 0;
    /// drawn into: a texture, or a multisampled renderbuffer when samples_ > 1
    unsigned fbo_ = 0, colour_ = 0;
    unsigned resolve_fbo_ = 0, resolve_colour_ = 0;  ///< single-sampled texture for reading
};

/// The current context's default framebuffer (a window's back buffer, before the swap), top
/// row first, alpha 255.
Image read_window_pixels(int width, int height);

}  // namespace neatfx::render
