// `neatfx export godot`: an effect as a Godot 3 (GLES3) scene, its network live in a generated
// particles shader: effect.tscn (a Particles node to drop into a project) with its shaders and
// texture, and preview.tscn in a small project.godot that shows it as neatfx renders it (the same
// camera, HDR light and tone curve). docs/engines/godot.md is the guide.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "export/godot_scene.h"
#include "fx/effect.h"
#include "render/offscreen.h"

namespace neatfx::exports {

/// The folder, seed and texture folder (GodotSceneRequest), and the preview's window and camera.
struct GodotRequest : GodotSceneRequest {
    int width = 512, height = 512;  ///< the preview's window, pixels, 16..8192
    std::optional<render::CameraPose> camera;  ///< nullopt: auto-framed as `neatfx render` does
    glm::vec3 background{0.02f, 0.02f, 0.035f};  ///< the preview's background, rgb 0..1
};

/// The preview camera of `neatfx render` for the effect: the pose, or auto-framed for the
/// seed (render/framing.h, auto_frame), at render::kDefaultFovDeg (45 degrees) vertical.
render::OrbitCamera godot_camera(const fx::CheckedEffect& effect, const GodotRequest& request);

/// Writes the scene's files (atomically, each). Nothing is written when the effect needs what
/// Godot 3's Particles node lacks: the error names it (shader::unsupported).
GodotResult export_godot(const fx::CheckedEffect& effect, const GodotRequest& request);

}  // namespace neatfx::exports
