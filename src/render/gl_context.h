// A headless OpenGL 3.3 core context through EGL with no display and no window: Mesa's
// surfaceless platform (llvmpipe where there is no GPU), else the EGL device platform (e.g. an
// NVIDIA driver), else the default display. The context has no default framebuffer: draw into a
// RenderTarget (render/render_target.h). Every failure is reported as text, never a crash.
#pragma once

#include <optional>
#include <string>

namespace neatfx::render {

/// An EGL display + OpenGL context made current on the calling thread. Move-only; the
/// destructor destroys the context (the display, shared by all, stays initialised).
class HeadlessContext {
public:
    HeadlessContext(HeadlessContext&& other) noexcept;
    HeadlessContext& operator=(HeadlessContext&& other) noexcept;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    ~HeadlessContext();

    /// Makes the context current on the calling thread again; false if EGL refuses.
    bool make_current() const;
    /// "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)" and the like.
    const std::string& description() const { return description_; }

private:
    friend std::optional<HeadlessContext> create_headless_context(std::string* error);
    HeadlessContext() = default;
    void release() noexcept;

    void* display_ = nullptr;  ///< EGLDisplay
    void* context_ = nullptr;  ///< EGLContext
    std::string description_;
};

/// Waits until the current context has run every command issued (glFinish): for timing.
void finish_gl();

/// A headless GL 3.3 core context, current on this thread; nullopt when none can be had (no EGL
/// library, no display, no GL 3.3 config), with the reason in *error when error is not null.
std::optional<HeadlessContext> create_headless_context(std::string* error = nullptr);

}  // namespace neatfx::render
