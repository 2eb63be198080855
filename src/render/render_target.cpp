// Offscreen framebuffers (textures, or multisampled renderbuffers resolved into one) and the
// read-back of a framebuffer into an image (render_target.h).
#include "render/render_target.h"

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include <epoxy/gl.h>

namespace neatfx::render {

namespace {

/// A framebuffer with one colour attachment: a multisampled renderbuffer (samples > 1) or a
/// texture (linear filtering, clamped at the edges, as ImGui::Image samples it).
bool make_fbo(int w, int h, int samples, unsigned* fbo, unsigned* colour) {
    glGenFramebuffers(1, fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, *fbo);
    if (samples > 1) {
        glGenRenderbuffers(1, colour);
        glBindRenderbuffer(GL_RENDERBUFFER, *colour);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *colour);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
    } else {
        glGenTextures(1, colour);
        glBindTexture(GL_TEXTURE_2D, *colour);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, *colour, 0);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE &&
                    glGetError() == GL_NO_ERROR;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return ok;
}

/// Reads width x height pixels of the bound read framebuffer into an image, top row first (GL's
/// rows run bottom to top).
Image read_bound(int width, int height) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image image(width, height);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    const size_t row = size_t(width) * 4;
    std::vector<uint8_t> tmp(row);
    for (int y = 0; y < height / 2; ++y) {
        uint8_t* a = image.rgba.data() + size_t(y) * row;
        uint8_t* b = image.rgba.data() + size_t(height - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return image;
}

}  // namespace

std::optional<RenderTarget> RenderTarget::create(int width, int height, int samples,
                                                 std::string* error) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    RenderTarget t;
    t.samples_ = samples > 1 ? std::min(samples, int(max_samples)) : 0;
    if (!t.resize(width, height, error)) return std::nullopt;
    return t;
}

bool RenderTarget::resize(int width, int height, std::string* error) {
    auto fail = [&](std::string message) {
        release();
        if (error != nullptr) *error = std::move(message);
        return false;
    };
    GLint max_side = 0, max_texture = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_side);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
    const int limit = std::min({kMaxTargetSide, int(max_side), int(max_texture)});
    if (width < 1 || height < 1 || width > limit || height > limit) {
        return fail("render target " + std::to_string(width) + "x" + std::to_string(height) +
                    ": each side must be 1.." + std::to_string(limit) + " pixels");
    }
    if (fbo_ != 0 && width == width_ && height == height_) return true;
    release();
    while (glGetError() != GL_NO_ERROR) {
    }
    if (!make_fbo(width, height, samples_, &fbo_, &colour_)) {
        return fail("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                    " framebuffer (out of memory?)");
    }
    if (samples_ > 1 && !make_fbo(width, height, 0, &resolve_fbo_, &resolve_colour_)) {
        return fail("cannot create the resolve framebuffer");
    }
    width_ = width;
    height_ = height;
    return true;
}

RenderTarget::RenderTarget(RenderTarget&& o) noexcept
    : width_(std::exchange(o.width_, 0)), height_(std::exchange(o.height_, 0)), samples_(o.samples_),
      fbo_(std::exchange(o.fbo_, 0u)), colour_(std::exchange(o.colour_, 0u)),
      resolve_fbo_(std::exchange(o.resolve_fbo_, 0u)),
      resolve_colour_(std::exchange(o.resolve_colour_, 0u)) {}

RenderTarget& RenderTarget::operator=(RenderTarget&& o) noexcept {
    if (this != &o) {
        release();
        width_ = std::exchange(o.width_, 0);
        height_ = std::exchange(o.height_, 0);
        samples_ = o.samples_;
        fbo_ = std::exchange(o.fbo_, 0u);
        colour_ = std::exchange(o.colour_, 0u);
        resolve_fbo_ = std::exchange(o.resolve_fbo_, 0u);
        resolve_colour_ = std::exchange(o.resolve_colour_, 0u);
    }
    return *this;
}

RenderTarget::~RenderTarget() { release(); }

void RenderTarget::release() noexcept {
    for (unsigned* f : {&fbo_, &resolve_fbo_}) {
        if (*f != 0) glDeleteFramebuffers(1, f);
        *f = 0;
    }
    if (colour_ != 0) {
        if (samples_ > 1) {
            glDeleteRenderbuffers(1, &colour_);
        } else {
            glDeleteTextures(1, &colour_);
        }
    }
    if (resolve_colour_ != 0) glDeleteTextures(1, &resolve_colour_);
    colour_ = resolve_colour_ = 0;
    width_ = height_ = 0;
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
}

void RenderTarget::unbind() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void RenderTarget::resolve() const {
    if (samples_ <= 1) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image RenderTarget::read() const {
    resolve();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, samples_ > 1 ? resolve_fbo_ : fbo_);
    Image image = read_bound(width_, height_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

Image read_window_pixels(int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    Image image = read_bound(std::max(width, 1), std::max(height, 1));
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

}  // namespace neatfx::render
