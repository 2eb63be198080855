// The shader generator: an effect's compiled network and update rule as source code for a GPU or
// a game engine, always generated, never kept by hand. Back ends: a GLSL 4.3 compute shader (the
// step of particle records in buffers), a GLSL ES 3.00 transform-feedback step for WebGL 2, Godot 3
// and Godot 4 particle shaders, and HLSL for Unity's VFX Graph and Unreal's Niagara. What each can
// express and why: docs/architecture.md ("Generated shaders"); the engine guides are in docs/engines/.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fx/effect.h"
#include "net/program.h"
#include "shader/literal.h"

namespace neatfx::shader {

enum class Backend : uint8_t {
    Glsl,     ///< GLSL 4.3 compute shader stepping particle records in buffers (glsl:: below)
    Godot,    ///< Godot 3 (GLES3) `shader_type particles;` for a Particles node's ShaderMaterial
    Godot4,   ///< Godot 4 `shader_type particles;` (start() and process()) for a GPUParticles3D
    VfxGraph, ///< HLSL functions for Custom HLSL blocks of Unity's VFX Graph (Init and Update)
    Niagara,  ///< HLSL bodies for Custom HLSL nodes of Unreal Niagara scratch-pad modules
    WebGl,    ///< GLSL ES 3.00 vertex shader for WebGL 2 transform feedback (webgl:: below)
};
inline constexpr int kBackendCount = 6;

/// "glsl", "godot", "godot4", "vfxgraph", "niagara", "webgl": the names of `neatfx export`.
std::string_view backend_name(Backend backend);
std::optional<Backend> backend_from_name(std::string_view name);

/// "" if `backend` can express `effect`, else what it lacks, naming the feature
/// ("godot: the beam class (curves through moving control points): Godot 3's Particles node
/// has no trails, ribbons or quads").
std::string unsupported(const fx::CheckedEffect& effect, Backend backend);

/// The source for `effect`, seeding its spawn draws with `seed`. Throws GenerateError with the
/// message of unsupported(), or naming a value that cannot be written.
std::string generate(const fx::CheckedEffect& effect, Backend backend, uint32_t seed = 1);

/// The contract between the GLSL back end and the code that runs it: buffer bindings, the
/// particle record (four vec4: position + size, colour + alpha, velocity + age, then time to
/// live, random constant, alive 0/1 and one spare), the passes and the uniform names.
namespace glsl {
inline constexpr int kLocalSize = 64;          ///< invocations per work group
inline constexpr int kParticleBinding = 0;     ///< std430 buffer of Particle records
inline constexpr int kFreeBinding = 1;         ///< std430 { uint count; uint slots[]; }
inline constexpr int kRecordFloats = 16;       ///< floats per Particle record (64 bytes)
inline constexpr int kPassEmit = 0;            ///< u_emit new particles into free slots
inline constexpr int kPassCommit = 1;          ///< one invocation: count -= the slots taken
inline constexpr int kPassUpdate = 2;          ///< one step of every live particle
}  // namespace glsl

/// The contract between the WebGL 2 back end and the page that runs it (web/preview.js): WebGL 2
/// has no compute shaders, so one step is a vertex shader drawn as one point per element record
/// (capacity owners of elements_per_owner records each, owner by owner) with the rasterizer off,
/// reading the record from four vec4 attributes and writing the next record to four vec4 outputs
/// captured by transform feedback (interleaved, in this order) into the other of two buffers. The
/// record is the GLSL one (glsl:: above) but for its spare float, which holds the spawn time
/// (seconds): a slot's trail points (copies of its record) belong to the particle there now only
/// when theirs is the same. A plane corner also reads its quad's corners before the step from
/// kRecordTexture, the record buffer copied into an RGBA32F texture of kRecordTextureWidth texels a
/// row (four texels a record; a quad's four records on one row). New owners go into a ring of
/// slots: owner o spawns when (o + capacity - u_emit_start) % capacity < u_emit and its slot is
/// free, with spawn number u_serial + that offset (all its elements alike); beams, which do not
/// emit, are reborn so in every free slot when the page sets u_emit to the capacity.
namespace webgl {
inline constexpr const char* kAttributes[4] = {"a_pos_size", "a_colour", "a_vel_age", "a_life"};
inline constexpr const char* kOutputs[4] = {"o_pos_size", "o_colour", "o_vel_age", "o_life"};
inline constexpr const char* kRecordTexture = "u_records";
inline constexpr int kRecordTextureWidth = 1024;
}  // namespace webgl

/// A GLSL 4.3 compute shader for tests: reads `program.num_inputs` floats per sample from
/// binding 0, runs the generated network code and writes `num_outputs` floats per sample to
/// binding 1; uniform uint u_count samples.
std::string glsl_network_kernel(const net::Program& program);

/// Godot 3 draw pass (`shader_type spatial;`): camera-facing billboards sized by the particle
/// transform, the texture `glow` times COLOR, blended additively or by alpha; colours are
/// converted to linear light unless the uniform `display_colours` is set (the preview scene,
/// whose viewport keeps 3D linear).
std::string godot_draw_shader(fx::BlendMode blend);

/// Godot 4 draw pass (`shader_type spatial;`): the texture `glow` (a `source_color` sampler)
/// times COLOR (neatfx's sRGB turned into linear light), blended additively or by alpha. Without
/// `trail`, camera-facing billboards sized by the particle transform; with it, the ribbons of a
/// trail-enabled GPUParticles3D whose draw pass is a RibbonTrailMesh (`render_mode
/// particle_trails`), fading toward the tail.
std::string godot4_draw_shader(fx::BlendMode blend, bool trail);

/// Godot 3 canvas shader of the preview scene: neatfx's tone curve (render/renderer.h,
/// tone_curve) with knee `knee` over the HDR viewport's additive light, added to `background`
/// (rgb 0..1); with `tone_map` false it only shows the viewport (drawn over its background).
std::string godot_tone_shader(float knee, bool tone_map, fx::Vec3 background);

}  // namespace neatfx::shader
