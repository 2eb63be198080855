// The parts of an effect's code every back end shares, written from the model's own tables: the
// network inputs and outputs from the port table (fx/layout.h), the settings it reads by their
// schema rows (fx/settings_schema.h), the spawn (shape, time to live, random constant) and one
// element's step of the update rule (bounded outputs, P += S*V*T, velocity frames, gravity, life
// curves, the class's move), as fx/system_update.cpp does it (docs/architecture.md, "Generated
// shaders").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fx/effect.h"
#include "fx/settings_schema.h"
#include "net/program.h"
#include "shader/writer.h"

namespace neatfx::shader {

/// The settings a piece of code reads, each by its schema row: as literals of the effect's value,
/// or as named parameters (uniforms) the back end declares from the same rows.
struct Settings {
    const fx::EffectSettings* values = nullptr;
    bool named = false;                          ///< parameters instead of literals
    std::vector<const fx::SettingField*> used;   ///< rows read so far, first use first

    /// The value of setting `key` in code: a literal, or its parameter name. Throws
    /// GenerateError for an unknown key or a value that is not finite.
    std::string get(std::string_view key);
};

/// "nfx_max_speed", "nfx_shape_size_x": the parameter name of a setting row.
std::string parameter_name(const fx::SettingField& field);
/// "max_speed = 2.0 units/s (0.0..1000.0): Top speed" for a comment beside a parameter.
std::string parameter_comment(const fx::SettingField& field, const fx::EffectSettings& values);

/// What the generated particle code cannot express for `effect` ("" when it can): a class other
/// than generic (and, when `trail_heads`, trail: its head particles; when `coupled`, beam and
/// plane: a back end that hands each element the owner's index and its quad's centre, as
/// write_spawn and write_update read them), recurrent connections.
std::string unsupported_effect(const fx::Effect& effect, bool trail_heads, bool coupled);

/// Writes one uniform draw in [0, 1) from the uint state variable `state` into a new float
/// `out` (a 32-bit integer hash, 24 bits of it used).
void write_random(Writer& w, const std::string& out, const std::string& state);
/// Writes `state = hash(state)`: mixing a seed or serial number before the first draw.
void write_hash(Writer& w, const std::string& state);

/// Writes a new element's `vec3 p` (system space, as its class places it), `float ttl` (seconds,
/// uniform in [ttl_min, ttl_max]) and `float rnd` (uniform in [-1, 1]), drawing from the uint
/// state `state`: a particle from the generation shape; a beam control point or a plane corner
/// from the code's `uint k` (its index in the owner), with the owner's ttl and rnd (the same state
/// in every element of the owner), a beam point along the line to the target with its own jitter,
/// a corner around the quad's `centre` (declared too).
void write_spawn(Writer& w, Settings& s, const fx::Effect& effect, const std::string& state);

/// Writes one element's step, its class's move included (the beam's axis and pinned ends, the
/// plane's rise). Reads `vec3 p` (system space, units; updated in place), `float age`, `ttl`
/// (seconds), `rnd`, `time` (seconds since the effect started; the network's T is
/// write_time_input of it) and `dt` (seconds); a beam point also `uint k` (its index), a plane
/// corner `float quad_cx, quad_cz` (its quad's centre before the step);
/// declares `vec3 v` (velocity, units/s before S), `vec4 colour` (rgb 0..1, alpha) and `float
/// size` (units). Ages are the caller's: they advance after this step.
void write_update(Writer& w, Settings& s, const fx::Effect& effect, const net::Program& program);

/// The program of the effect as the generated code runs it (net::compile with the layout's
/// names).
net::Program effect_program(const fx::Effect& effect);

}  // namespace neatfx::shader
