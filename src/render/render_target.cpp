#include "render/render_target.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include <epoxy/gl.h>

namespace neatfx::render {

namespace {

bool make_fbo(int w, int h, int samples, unsigned* fbo, unsigned* rb) {
    glGenFramebuffers(1, fbo);
    glGenRenderbuffers(1, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, *rb);
    if (samples > 1) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, *fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *rb);
    const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE &&
                    glGetError() == GL_NO_ERROR;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return ok;
}

}  // namespace

std::optional<RenderTarget> RenderTarget::create(int width, int height, int samples,
                                                 std::string* error) {
    auto fail = [&](std::string message) -> std::optional<RenderTarget> {
        if (error != nullptr) *error = std::move(message);
        return std::nullopt;
    };
    GLint max_side = 0, max_samples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_side);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const int limit = std::min(kMaxTargetSide, int(max_side));
    if (width < 1 || height < 1 || width > limit || height > limit) {
        return fail("render target " + std::to_string(width) + "x" + std::to_string(height) +
                    ": each side must be 1.." + std::to_string(limit) + " pixels");
    }
    while (glGetError() != GL_NO_ERROR) {
    }
    RenderTarget t;
    t.width_ = width;
    t.height_ = height;
    t.samples_ = samples > 1 ? std::min(samples, int(max_samples)) : 0;
    if (!make_fbo(width, height, t.samples_, &t.fbo_, &t.colour_)) {
        return fail("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                    " framebuffer (out of memory?)");
    }
    if (t.samples_ > 1 && !make_fbo(width, height, 0, &t.resolve_fbo_, &t.resolve_colour_)) {
        return fail("cannot create the resolve framebuffer");
    }
    return t;
}

RenderTarget::RenderTarget(RenderTarget&& o) noexcept
    : width_(o.width_), height_(o.height_), samples_(o.samples_),
      fbo_(std::exchange(o.fbo_, 0u)), colour_(std::exchange(o.colour_, 0u)),
      resolve_fbo_(std::exchange(o.resolve_fbo_, 0u)),
      resolve_colour_(std::exchange(o.resolve_colour_, 0u)) {}

RenderTarget& RenderTarget::operator=(RenderTarget&& o) noexcept {
    if (this != &o) {
        release();
        width_ = o.width_;
        height_ = o.height_;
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
    for (unsigned* r : {&colour_, &resolve_colour_}) {
        if (*r != 0) glDeleteRenderbuffers(1, r);
        *r = 0;
    }
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
}

Image RenderTarget::read() const {
    unsigned source = fbo_;
    if (samples_ > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
        source = resolve_fbo_;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    Image image(width_, height_);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // GL's rows run bottom to top: flip.
    const size_t row = size_t(width_) * 4;
    std::vector<uint8_t> tmp(row);
    for (int y = 0; y < height_ / 2; ++y) {
        uint8_t* a = image.rgba.data() + size_t(y) * row;
        uint8_t* b = image.rgba.data() + size_t(height_ - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return image;
}

}  // namespace neatfx::render
