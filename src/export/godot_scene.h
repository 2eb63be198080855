// What the Godot 3 and Godot 4 scene exports (export/godot.h, export/godot4.h) share: the node's
// emission and visibility box from the effect's settings, numbers and texture bytes as scene text,
// and writing the scene's files into its folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "fx/effect.h"
#include "render/image.h"
#include "shader/generate.h"

namespace neatfx::exports {

/// What both scene exports take.
struct GodotSceneRequest {
    std::filesystem::path folder;       ///< written into (made if missing; its parent must exist)
    uint32_t seed = 1;                  ///< seeds the particles' draws (the shader's nfx_seed)
    std::filesystem::path texture_dir;  ///< the folder the effect's texture path is relative to
};

/// What a scene export did.
struct GodotResult {
    std::string error;                  ///< "" on success; else what the scene cannot express
    std::vector<std::string> warnings;  ///< e.g. a texture that fell back to the glow
    std::vector<std::string> files;     ///< paths written, in order
};

/// amount, lifetime, explosiveness, one_shot of a Godot particle node for the settings
/// (shader::unsupported has refused what does not map): a stream keeps the rate (amount /
/// lifetime = emission_rate) and lives at least ttl_max; a burst is amount particles at once,
/// every burst_interval or once.
struct GodotEmission {
    uint32_t amount = 1;
    float lifetime = 1.0f, explosiveness = 0.0f;
    bool one_shot = false;
};
GodotEmission godot_emission(const fx::EffectSettings& s);

/// Half the side of a box around the emitter that holds every particle of its life: the shape,
/// the top speed in every axis for the longest life, gravity's fall and the largest size.
float godot_reach(const fx::EffectSettings& s);

/// A float as scene text (shortest round trip, always with a '.').
std::string scene_number(float x);

/// The image's bytes as "r, g, b, a, r, ..." for a PoolByteArray( ) or PackedByteArray( ).
std::string scene_bytes(const render::Image& image);

/// The README paragraphs both versions share: the node moves the emitter, the seed, and (with
/// `has_script`) effect.gd keeping the effect's time.
std::string readme_node_paragraphs(bool has_script);

/// A scene's files: (name, bytes), written in this order.
using SceneFiles = std::vector<std::pair<std::string, std::string>>;

/// The skeleton of both exports: refuses what `backend` cannot express (shader::unsupported),
/// makes the files (`make_files`; a shader::GenerateError becomes the error), adds particle.tres
/// (`texture_resource` of the effect's texture, relative to q.texture_dir), then makes q.folder if
/// missing and writes each file atomically. Nothing is written when any step before fails.
GodotResult export_scene(const fx::CheckedEffect& effect, shader::Backend backend, const GodotSceneRequest& q,
                         const std::function<SceneFiles()>& make_files,
                         std::string (*texture_resource)(const render::Image&));

}  // namespace neatfx::exports
