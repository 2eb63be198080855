#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <system_error>
#include <utility>

#include <epoxy/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "render/geometry.h"
#include "render/gpu_system.h"
#include "shader/generate.h"

namespace neatfx::render {

struct Renderer::Gl {
    ShaderProgram billboard, mesh, tonemap;
    GLuint billboard_vao = 0, quad_vbo = 0, instance_vbo = 0;
    GLuint mesh_vao = 0, mesh_vbo = 0, empty_vao = 0;
    GLuint gpu_vao = 0;  // a GpuSystem's records as billboard instances (made on first use)
    std::vector<BillboardInstance> billboards;  // reused every frame
    std::vector<MeshVertex> vertices;
    // The HDR buffer additive effects are drawn into (multisampled like the target when it is),
    // and its single-sampled texture the tone-mapping pass reads.
    GLuint hdr_fbo = 0, hdr_rb = 0, hdr_resolve_fbo = 0, hdr_texture = 0;
    int hdr_width = 0, hdr_height = 0, hdr_samples = 0;

    void release_hdr() {
        const GLuint fbos[] = {hdr_fbo, hdr_resolve_fbo};
        glDeleteFramebuffers(2, fbos);
        glDeleteRenderbuffers(1, &hdr_rb);
        glDeleteTextures(1, &hdr_texture);
        hdr_fbo = hdr_rb = hdr_resolve_fbo = hdr_texture = 0;
        hdr_width = hdr_height = hdr_samples = 0;
    }
    /// The HDR buffers at this size and sample count; false if GL cannot make them.
    bool ensure_hdr(int w, int h, int samples) {
        if (hdr_texture && w == hdr_width && h == hdr_height && samples == hdr_samples) return true;
        release_hdr();
        glGenTextures(1, &hdr_texture);
        glBindTexture(GL_TEXTURE_2D, hdr_texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glGenFramebuffers(1, &hdr_resolve_fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, hdr_resolve_fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, hdr_texture, 0);
        bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        if (ok && samples > 1) {
            glGenRenderbuffers(1, &hdr_rb);
            glBindRenderbuffer(GL_RENDERBUFFER, hdr_rb);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA16F, w, h);
            glGenFramebuffers(1, &hdr_fbo);
            glBindFramebuffer(GL_FRAMEBUFFER, hdr_fbo);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, hdr_rb);
            ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
            glBindRenderbuffer(GL_RENDERBUFFER, 0);
        }
        glBindTexture(GL_TEXTURE_2D, 0);
        if (!ok || glGetError() != GL_NO_ERROR) {
            release_hdr();
            return false;
        }
        hdr_width = w;
        hdr_height = h;
        hdr_samples = samples;
        return true;
    }

    ~Gl() {
        release_hdr();
        const GLuint buffers[] = {quad_vbo, instance_vbo, mesh_vbo};
        glDeleteBuffers(3, buffers);
        const GLuint arrays[] = {billboard_vao, mesh_vao, empty_vao, gpu_vao};
        glDeleteVertexArrays(4, arrays);
    }
};

float beam_width(const RenderStyle& style, const fx::EffectSettings& settings) {
    return style.beam_width > 0.0f ? style.beam_width : settings.particle_size * 2.0f;
}

float tone_curve(float m) {
    if (!(m > kToneKnee)) return m;
    return kToneKnee + (1.0f - kToneKnee) * (1.0f - std::exp(-(m - kToneKnee) / (1.0f - kToneKnee)));
}

namespace {

void float_attrib(GLuint index, int size, size_t stride, size_t offset, bool instanced) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, GLsizei(stride),
                          reinterpret_cast<const void*>(offset));
    glVertexAttribDivisor(index, instanced ? 1 : 0);
}

void set_blend(fx::BlendMode mode) {
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    if (mode == fx::BlendMode::Additive) {
        glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    } else {
        glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
}

void set_common_uniforms(const ShaderProgram& p, const glm::mat4& view, const glm::mat4& proj,
                         float intensity, bool textured) {
    glUseProgram(p.id());
    glUniformMatrix4fv(p.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(p.uniform("u_proj"), 1, GL_FALSE, glm::value_ptr(proj));
    glUniform1f(p.uniform("u_intensity"), intensity);
    glUniform1i(p.uniform("u_textured"), textured ? 1 : 0);
    glUniform1i(p.uniform("u_texture"), 0);
}

}  // namespace

std::optional<Renderer> Renderer::create(std::string* error) {
    if (epoxy_gl_version() < 33) {
        if (error != nullptr) *error = "the renderer needs a current OpenGL 3.3 core context";
        return std::nullopt;
    }
    Renderer r;
    r.gl_ = std::make_unique<Gl>();
    Gl& g = *r.gl_;
    g.billboard = ShaderProgram::build(kBillboardVertexShader, kParticleFragmentShader, error);
    if (!g.billboard.valid()) return std::nullopt;
    g.mesh = ShaderProgram::build(kMeshVertexShader, kParticleFragmentShader, error);
    if (!g.mesh.valid()) return std::nullopt;
    g.tonemap = ShaderProgram::build(kToneMapVertexShader, kToneMapFragmentShader, error);
    if (!g.tonemap.valid()) return std::nullopt;
    glGenVertexArrays(1, &g.empty_vao);  // the tone-mapping triangle has no vertex buffer

    // Billboards: a static unit quad (two triangles) plus the per-instance buffer.
    static constexpr float kQuad[] = {-0.5f, -0.5f, 0.5f, -0.5f, 0.5f,  0.5f,
                                      -0.5f, -0.5f, 0.5f, 0.5f,  -0.5f, 0.5f};
    glGenVertexArrays(1, &g.billboard_vao);
    glBindVertexArray(g.billboard_vao);
    glGenBuffers(1, &g.quad_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.quad_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof kQuad, kQuad, GL_STATIC_DRAW);
    float_attrib(0, 2, 2 * sizeof(float), 0, false);
    glGenBuffers(1, &g.instance_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.instance_vbo);
    constexpr size_t kStride = sizeof(BillboardInstance);
    float_attrib(1, 3, kStride, offsetof(BillboardInstance, x), true);
    float_attrib(2, 4, kStride, offsetof(BillboardInstance, r), true);
    float_attrib(3, 1, kStride, offsetof(BillboardInstance, size), true);

    glGenVertexArrays(1, &g.mesh_vao);
    glBindVertexArray(g.mesh_vao);
    glGenBuffers(1, &g.mesh_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.mesh_vbo);
    constexpr size_t kMesh = sizeof(MeshVertex);
    float_attrib(0, 3, kMesh, offsetof(MeshVertex, x), false);
    float_attrib(1, 4, kMesh, offsetof(MeshVertex, r), false);
    float_attrib(2, 2, kMesh, offsetof(MeshVertex, u), false);
    float_attrib(3, 1, kMesh, offsetof(MeshVertex, q), false);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (glGetError() != GL_NO_ERROR) {
        if (error != nullptr) *error = "OpenGL error while creating the renderer's buffers";
        return std::nullopt;
    }
    return r;
}

Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

void Renderer::clear(const glm::vec4& background) const {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_FALSE);
    glClearColor(background.r * background.a, background.g * background.a,
                 background.b * background.a, background.a);  // premultiplied
    glClear(GL_COLOR_BUFFER_BIT);
}

const Renderer::TextureEntry& Renderer::texture_for(const std::string& name, const RenderStyle& style) {
    std::string key;
    if (!name.empty()) {
        std::filesystem::path p(name);
        if (p.is_relative() && !style.texture_dir.empty()) p = style.texture_dir / p;
        key = p.lexically_normal().string();
    }
    auto it = textures_.find(key);
    if (it != textures_.end()) return it->second;
    std::string warning;
    TextureEntry entry;
    entry.texture = Texture(load_texture_image(key, &warning));
    entry.builtin = key.empty() || !warning.empty();
    if (!warning.empty()) warnings_.push_back(warning);
    return textures_.emplace(key, std::move(entry)).first->second;
}

/// What one draw shares between its geometry calls: the matrices, the blend, and where additive
/// light goes (the HDR buffer, tone-mapped onto the caller's target by end_pass).
struct Renderer::Pass {
    glm::mat4 view, proj;
    glm::vec3 eye, origin;
    fx::BlendMode blend;
    float intensity;
    bool hdr;
    GLint target_fbo;
    GLint viewport[4];
};

Renderer::Pass Renderer::begin_pass(const glm::vec3& origin, fx::BlendMode settings_blend, const std::string& texture,
                                    const OrbitCamera& camera, const RenderStyle& style, int width, int height) {
    draw_calls_ = 0;
    Gl& g = *gl_;
    Pass pass{camera.view(),
              camera.projection(height > 0 ? float(width) / float(height) : 1.0f),
              camera.eye(),
              origin,
              style.blend.value_or(settings_blend),
              std::clamp(style.intensity, 0.0f, 16.0f),
              false,
              0,
              {0, 0, width, height}};
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);  // planes show both faces

    if (style.ground_grid) {
        g.vertices.clear();
        build_grid(origin, style.grid_spacing, style.grid_half_lines, style.grid_colour, g.vertices);
        set_blend(fx::BlendMode::Alpha);
        draw_mesh(pass, GL_LINES, false);
    }

    // Additive light goes into the HDR buffer and is tone-mapped onto the target at the end.
    GLint samples = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &pass.target_fbo);
    glGetIntegerv(GL_VIEWPORT, pass.viewport);
    glGetIntegerv(GL_SAMPLES, &samples);
    pass.hdr = style.tone_map && pass.blend == fx::BlendMode::Additive &&
               g.ensure_hdr(pass.viewport[2], pass.viewport[3], samples > 1 ? samples : 0);
    if (pass.hdr) {
        glBindFramebuffer(GL_FRAMEBUFFER, g.hdr_fbo ? g.hdr_fbo : g.hdr_resolve_fbo);
        glViewport(0, 0, pass.viewport[2], pass.viewport[3]);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    const TextureEntry& tex = texture_for(texture, style);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex.texture.id());
    texture_builtin_ = tex.builtin;
    set_blend(pass.blend);
    return pass;
}

void Renderer::draw_mesh(const Pass& pass, GLenum mode, bool textured) {
    Gl& g = *gl_;
    if (g.vertices.empty()) return;
    set_common_uniforms(g.mesh, pass.view, pass.proj, pass.intensity, textured);
    glBindVertexArray(g.mesh_vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.mesh_vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(g.vertices.size() * sizeof(MeshVertex)), g.vertices.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(mode, 0, GLsizei(g.vertices.size()));
    ++draw_calls_;
}

void Renderer::draw_billboards(const Pass& pass, GLuint vao, size_t count) {
    Gl& g = *gl_;
    set_common_uniforms(g.billboard, pass.view, pass.proj, pass.intensity, true);
    glUniform3f(g.billboard.uniform("u_origin"), pass.origin.x, pass.origin.y, pass.origin.z);
    glBindVertexArray(vao);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, GLsizei(count));
    ++draw_calls_;
}

void Renderer::end_pass(const Pass& pass) {
    Gl& g = *gl_;
    if (pass.hdr) {
        const GLint* vp = pass.viewport;
        if (g.hdr_fbo) {  // resolve the samples
            glBindFramebuffer(GL_READ_FRAMEBUFFER, g.hdr_fbo);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.hdr_resolve_fbo);
            glBlitFramebuffer(0, 0, vp[2], vp[3], 0, 0, vp[2], vp[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(pass.target_fbo));
        glViewport(vp[0], vp[1], vp[2], vp[3]);
        glUseProgram(g.tonemap.id());
        glUniform1i(g.tonemap.uniform("u_hdr"), 0);
        glUniform1f(g.tonemap.uniform("u_knee"), kToneKnee);
        glBindTexture(GL_TEXTURE_2D, g.hdr_texture);
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // light adds; coverage composites
        glBindVertexArray(g.empty_vao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glUseProgram(0);
}

void Renderer::draw(const fx::System& system, const OrbitCamera& camera, const RenderStyle& style,
                    int width, int height) {
    Gl& g = *gl_;
    const fx::Vec3 sp = system.position();
    const Pass pass = begin_pass(glm::vec3(sp.x, sp.y, sp.z), system.settings().blend, system.settings().texture,
                                 camera, style, width, height);
    g.vertices.clear();
    const fx::ClassInfo& info = system.class_info();
    switch (info.geometry) {
        case fx::Geometry::Curves:
            build_beams(system, pass.eye, style.beam_segments, beam_width(style, system.settings()), texture_builtin_,
                        g.vertices);
            break;
        case fx::Geometry::Quads:
            build_planes(system, pass.eye, pass.blend == fx::BlendMode::Alpha, g.vertices);
            break;
        case fx::Geometry::Particles:
            if (style.trail_ribbon && info.trails) build_trail_ribbons(system, pass.eye, g.vertices);
            break;
    }
    draw_mesh(pass, GL_TRIANGLES, true);

    build_billboards(system, !style.trail_ribbon, g.billboards);
    if (pass.blend == fx::BlendMode::Alpha) sort_back_to_front(g.billboards, pass.origin, pass.eye);
    if (!g.billboards.empty()) {
        glBindBuffer(GL_ARRAY_BUFFER, g.instance_vbo);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(g.billboards.size() * sizeof(BillboardInstance)),
                     g.billboards.data(), GL_STREAM_DRAW);
        draw_billboards(pass, g.billboard_vao, g.billboards.size());
    }
    end_pass(pass);
}

void Renderer::draw(const GpuSystem& system, const OrbitCamera& camera, const RenderStyle& style, int width,
                    int height) {
    Gl& g = *gl_;
    const fx::EffectSettings& settings = system.effect()->settings;
    const Pass pass = begin_pass(glm::vec3(0.0f), settings.blend, settings.texture, camera, style, width, height);
    // The particle records are the billboards' instances: position + size, then colour + alpha
    // (shader::glsl's layout). A dead record has size 0 and draws nothing, so no count is read back.
    if (g.gpu_vao == 0) glGenVertexArrays(1, &g.gpu_vao);
    glBindVertexArray(g.gpu_vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.quad_vbo);
    float_attrib(0, 2, 2 * sizeof(float), 0, false);
    glBindBuffer(GL_ARRAY_BUFFER, system.buffer());
    constexpr size_t kRecord = shader::glsl::kRecordFloats * sizeof(float);
    float_attrib(1, 3, kRecord, 0, true);
    float_attrib(2, 4, kRecord, 4 * sizeof(float), true);
    float_attrib(3, 1, kRecord, 3 * sizeof(float), true);
    draw_billboards(pass, g.gpu_vao, system.capacity());
    end_pass(pass);
}

std::vector<std::string> Renderer::take_warnings() { return std::exchange(warnings_, {}); }

}  // namespace neatfx::render
