// An offscreen framebuffer of W x H RGBA8 pixels (optionally multisampled, resolved on read),
// the headless context's stand-in for a window, read back into memory top row first.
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

    RenderTarget(RenderTarget&& other) noexcept;
    RenderTarget& operator=(RenderTarget&& other) noexcept;
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;
    ~RenderTarget();

    /// Binds the target for drawing and sets the viewport to its full size.
    void bind() const;
    /// Resolves (when multisampled) and reads the pixels: RGBA8, top row first, as drawn
    /// (premultiplied colour when the renderer's blending produced it).
    Image read() const;

    int width() const { return width_; }    ///< pixels
    int height() const { return height_; }  ///< pixels
    int samples() const { return samples_; }

private:
    RenderTarget() = default;
    void release() noexcept;

    int width_ = 0, height_ = 0, samples_ = 0;
    unsigned fbo_ = 0, colour_ = 0;                ///< drawn into (multisampled when samples_ > 1)
    unsigned resolve_fbo_ = 0, resolve_colour_ = 0;  ///< single-sampled copy for reading
};

}  // namespace neatfx::render
