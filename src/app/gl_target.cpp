/// Framebuffer-object textures and the window read-back (gl_target.h).
#include "app/gl_target.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include <epoxy/gl.h>

namespace neatfx::app {

GlTarget::GlTarget(GlTarget&& other) noexcept
    : fbo_(std::exchange(other.fbo_, 0u)), texture_(std::exchange(other.texture_, 0u)),
      width_(std::exchange(other.width_, 0)), height_(std::exchange(other.height_, 0)) {}

GlTarget& GlTarget::operator=(GlTarget&& other) noexcept {
    if (this != &other) {
        release();
        fbo_ = std::exchange(other.fbo_, 0u);
        texture_ = std::exchange(other.texture_, 0u);
        width_ = std::exchange(other.width_, 0);
        height_ = std::exchange(other.height_, 0);
    }
    return *this;
}

GlTarget::~GlTarget() { release(); }

void GlTarget::release() noexcept {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (texture_) glDeleteTextures(1, &texture_);
    fbo_ = texture_ = 0;
    width_ = height_ = 0;
}

bool GlTarget::ensure(int width, int height) {
    width = std::clamp(width, 1, 4096);
    height = std::clamp(height, 1, 4096);
    if (fbo_ && width == width_ && height == height_) return true;
    release();
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!ok) {
        release();
        return false;
    }
    width_ = width;
    height_ = height;
    return true;
}

void GlTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
}

void GlTarget::unbind() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

render::Image read_window_pixels(int width, int height) {
    render::Image img(std::max(width, 1), std::max(height, 1));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    // GL rows are bottom first; images are top first.
    const size_t row = size_t(img.width) * 4;
    std::vector<uint8_t> tmp(row);
    for (int y = 0; y < img.height / 2; ++y) {
        uint8_t* a = img.rgba.data() + size_t(y) * row;
        uint8_t* b = img.rgba.data() + size_t(img.height - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
}

}  // namespace neatfx::app
