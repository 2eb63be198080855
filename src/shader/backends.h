// The back ends behind shader::generate (shader/generate.h), one file each; internal to shader/.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "fx/effect.h"
#include "shader/effect_code.h"

namespace neatfx::shader {

/// The header comment every generated file starts with (`comment` is "//"): what made it, the
/// class, network and layout, and every setting the code reads, by its schema row.
std::string file_header(const fx::Effect& effect, const std::string& what, const Settings& used);

std::string generate_glsl(const fx::Effect& effect, uint32_t seed);
std::string generate_godot(const fx::Effect& effect, uint32_t seed);
std::string generate_godot4(const fx::Effect& effect, uint32_t seed);
std::string generate_vfxgraph(const fx::Effect& effect, uint32_t seed);
std::string generate_niagara(const fx::Effect& effect, uint32_t seed);
std::string generate_webgl(const fx::Effect& effect, uint32_t seed);

/// Writes the GLSL dialects' step of one particle record (glsl:: in shader/generate.h): reads
/// `vec3 p`, `age`, `ttl` and `rnd` from the record's vec4 expressions `pos_size`, `vel_age` and
/// `life`, the time from the uniform u_time, then write_update and `age += dt;`. The caller writes
/// the record back (alive while age < ttl).
void write_record_update(Writer& w, Settings& s, const fx::Effect& effect, const net::Program& program,
                         const std::string& pos_size, const std::string& vel_age, const std::string& life);

/// What a Godot particle node cannot do for these settings ("" when it can): a stream and bursts
/// at once, bursts closer than the longest life, an effect that emits nothing. `engine` ("Godot
/// 3") and `node` ("Particles node") name it in the message.
std::string godot_emission_problem(const fx::EffectSettings& s, std::string_view engine, std::string_view node);

}  // namespace neatfx::shader
