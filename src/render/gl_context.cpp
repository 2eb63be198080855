#include "render/gl_context.h"

#include <cstdio>
#include <cstring>
#include <utility>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace neatfx::render {

namespace {

std::string egl_error_text(const char* what) {
    return std::string(what) + " failed (EGL error 0x" + [] {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%04X", static_cast<unsigned>(eglGetError()));
        return std::string(buf);
    }() + ")";
}

bool has_extension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    }
    return false;
}

// Tries the platforms in order: Mesa surfaceless, the first EGL device, the default display.
EGLDisplay open_display(std::string* why) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client == nullptr) {
        *why = "EGL client extensions are unavailable (no EGL 1.5 / EGL_EXT_client_extensions)";
        return EGL_NO_DISPLAY;
    }
    if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                                nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
    }
    if (has_extension(client, "EGL_EXT_platform_device") &&
        has_extension(client, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[8];
        EGLint n = 0;
        if (eglQueryDevicesEXT(8, devices, &n) && n > 0) {
            EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
            if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
        }
    }
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
    *why = "no EGL display (tried Mesa surfaceless, EGL device and the default display; on a "
           "machine without a GPU install Mesa: libegl-mesa0 libgl1-mesa-dri)";
    return EGL_NO_DISPLAY;
}

}  // namespace

HeadlessContext::HeadlessContext(HeadlessContext&& other) noexcept
    : display_(std::exchange(other.display_, nullptr)),
      context_(std::exchange(other.context_, nullptr)),
      description_(std::move(other.description_)) {}

HeadlessContext& HeadlessContext::operator=(HeadlessContext&& other) noexcept {
    if (this != &other) {
        release();
        display_ = std::exchange(other.display_, nullptr);
        context_ = std::exchange(other.context_, nullptr);
        description_ = std::move(other.description_);
    }
    return *this;
}

HeadlessContext::~HeadlessContext() { release(); }

void HeadlessContext::release() noexcept {
    if (display_ == nullptr) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != nullptr) eglDestroyContext(display_, context_);
    // No eglTerminate: an EGL display is one per process and platform, shared by every
    // HeadlessContext (terminating it would pull the display from under the others); it stays
    // initialised until exit, and the next create_headless_context reuses it at no cost.
    eglReleaseThread();
    display_ = nullptr;
    context_ = nullptr;
}

bool HeadlessContext::make_current() const {
    return display_ != nullptr &&
           eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

std::optional<HeadlessContext> create_headless_context(std::string* error) {
    std::string why;
    auto fail = [&](std::string message) -> std::optional<HeadlessContext> {
        if (error != nullptr) *error = "headless OpenGL: " + std::move(message);
        return std::nullopt;
    };
    HeadlessContext ctx;
    EGLDisplay display = open_display(&why);
    if (display == EGL_NO_DISPLAY) return fail(why);
    ctx.display_ = display;  // from here the destructor cleans up
    if (!eglBindAPI(EGL_OPENGL_API)) return fail(egl_error_text("eglBindAPI(EGL_OPENGL_API)"));

    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,   EGL_RED_SIZE,     8,
                                     EGL_GREEN_SIZE,   8,                EGL_BLUE_SIZE,
                                     8,                EGL_ALPHA_SIZE,   8,
                                     EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display, config_attribs, &config, 1, &configs) || configs < 1) {
        return fail("no EGL config with OpenGL and 8-bit RGBA");
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
    if (context == EGL_NO_CONTEXT) return fail(egl_error_text("eglCreateContext (GL 3.3 core)"));
    ctx.context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        return fail(egl_error_text("eglMakeCurrent (surfaceless)"));
    }
    if (epoxy_gl_version() < 33) return fail("the context is older than OpenGL 3.3");
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    ctx.description_ = std::string("OpenGL ") + (version ? version : "?") + ", " +
                       (renderer ? renderer : "?");
    return ctx;
}

void finish_gl() { glFinish(); }

}  // namespace neatfx::render
