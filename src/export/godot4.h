// `neatfx export godot4`: an effect as a Godot 4 scene, its network live in a generated particles
// shader: effect.tscn (a GPUParticles3D to instance in a project; trail effects with trail ribbons)
// with its .gdshader files, the texture as a text resource (no import step) and a README.
// docs/engines/godot4.md is the guide.
#pragma once

#include "export/godot_scene.h"
#include "fx/effect.h"

namespace neatfx::exports {

/// The trail's life in seconds as neatfx keeps it (trail_length points, one every
/// max(trail_interval, 1/60 s)), clamped to what GPUParticles3D's trail_lifetime takes.
float godot4_trail_lifetime(const fx::EffectSettings& s);

/// Writes the scene's files (atomically, each). Nothing is written when the effect needs what
/// Godot 4's GPUParticles3D lacks: the error names it (shader::unsupported).
GodotResult export_godot4(const fx::CheckedEffect& effect, const GodotSceneRequest& request);

}  // namespace neatfx::exports
