// The shading dialects the back ends write (GLSL 4.3, GLSL ES 3.00 for WebGL 2, Godot's shading
// language, HLSL) and a line writer with indentation. The generated code uses only what all of them
// share, so the dialect changes little more than the vector type names and `precise`.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace neatfx::shader {

enum class Dialect : uint8_t { Glsl, GlslEs, Godot, Hlsl };

struct Writer {
    Dialect dialect = Dialect::Glsl;
    std::string text;
    int depth = 0;  ///< indentation, 4 spaces each

    /// Appends `line` indented, and a newline.
    void line(std::string_view line);
    /// "vec3" or "float3" (n = 2..4).
    std::string vec(int n) const;
    /// "precise " in GLSL 4.3 (no fused multiply-adds or reassociation of this value), else ""
    /// (GLSL ES 3.00 has no `precise`).
    std::string precise() const { return dialect == Dialect::Glsl ? "precise " : ""; }
};

}  // namespace neatfx::shader
