// The renderer's GLSL 3.30 core shaders (their one home) and a compiled-program wrapper: billboard
// (instanced camera-facing quads) and mesh (ribbons, quads, grid lines), both premultiplied.
#pragma once

#include <string>

namespace neatfx::render {

/// Billboard vertex shader. Per vertex: a_corner (-0.5..0.5 quad corner). Per instance: i_pos
/// (system space, units), i_colour (rgb 0..1, alpha 0..1), i_size (width, units).
extern const char* const kBillboardVertexShader;
/// Mesh vertex shader. Per vertex: a_pos (world units), a_colour (rgb, alpha), a_uv and a_q, the
/// projective weight (1, or per plane-quad corner: render/geometry.h, plane_quad).
extern const char* const kMeshVertexShader;
/// Shared fragment shader: texture (premultiplied) * colour * alpha * intensity, with uv and
/// colour divided by the interpolated q.
extern const char* const kParticleFragmentShader;

/// Tone-mapping pass: a fullscreen triangle (from gl_VertexID) that reads the additive HDR
/// buffer u_hdr (premultiplied, linear, unbounded) and writes c * T(m) / m with m the largest
/// channel and T the curve of render/renderer.h (tone_curve), knee u_knee.
extern const char* const kToneMapVertexShader;
extern const char* const kToneMapFragmentShader;

/// A linked GL program; move-only; deletes the program when destroyed. Needs a current context.
class ShaderProgram {
public:
    ShaderProgram() = default;
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    ~ShaderProgram();

    /// Compiles and links; on failure returns an empty program with the GL info log in *error.
    static ShaderProgram build(const char* vertex, const char* fragment, std::string* error);

    bool valid() const { return id_ != 0; }
    unsigned id() const { return id_; }
    /// glGetUniformLocation, -1 when the uniform does not exist or was optimised out.
    int uniform(const char* name) const;

private:
    unsigned id_ = 0;
};

}  // namespace neatfx::render
