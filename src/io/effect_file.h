// The effect file (`*.neatfx`): an evo::EffectAsset as versioned, strictly validated JSON. Every
// field, type, range and default is in docs/file-format.md; the settings part is written and
// read from the schema table (fx/settings_schema.h). Older versions load through the migrations
// in effect_file.cpp; a newer version is refused. Errors name the field path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "evo/asset.h"
#include "fx/settings_schema.h"

namespace neatfx::io {

/// Thrown for any bad effect file or failed save; what() = "field.path: reason" (load_effect and
/// save_effect prefix the file path).
struct EffectFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline constexpr int kEffectFormatVersion = 3;            ///< bump with a migration when the format changes
inline constexpr size_t kMaxEffectFileBytes = 16u << 20;  ///< bytes; larger files are refused before reading

/// The JSON object for `asset` (format version kEffectFormatVersion).
nlohmann::json effect_to_json(const evo::EffectAsset& asset);

/// Parses and validates a JSON object of any version up to kEffectFormatVersion (older ones
/// migrated); strict. `legacy_salt`: the namespace version-1 hidden node ids are renamed into
/// (neat::legacy_node_id; a session passes its own so its candidates keep aligning); nullopt =
/// the file's own (from its lineage id). Throws EffectFileError naming the field path.
evo::EffectAsset effect_from_json(const nlohmann::json& j,
                                  std::optional<uint64_t> legacy_salt = std::nullopt);

/// Pretty JSON (2-space indent), keys in the order of docs/file-format.md, trailing newline.
std::string effect_to_text(const evo::EffectAsset& asset);

/// Parses and validates text; refuses text over kMaxEffectFileBytes before parsing and any
/// non-JSON or invalid content. Throws EffectFileError.
evo::EffectAsset effect_from_text(std::string_view text);

/// Reads and validates a file; its size is checked (<= kMaxEffectFileBytes) before reading.
/// Throws EffectFileError whose message begins with the path.
evo::EffectAsset load_effect(const std::filesystem::path& path);

/// Writes atomically (io/atomic_write.h). On failure (unwritable folder, full disk, path is a
/// folder) throws EffectFileError naming the path and leaves any old file intact.
void save_effect(const std::filesystem::path& path, const evo::EffectAsset& asset);

/// The "settings" object: every schema field, Vec3 components as {"x", "y", "z"}.
nlohmann::json settings_to_json(const fx::EffectSettings& settings);

/// One field of `settings` as that object writes it (a Choice by name, a Flag as true or false).
nlohmann::json field_to_json(const fx::EffectSettings& settings, const fx::SettingField& field);
/// Reads one field so written into `settings`; EffectFileError naming `where` for a wrong type or
/// name (ranges are check_effect's).
void field_from_json(const nlohmann::json& j, const std::string& where, const fx::SettingField& field,
                     fx::EffectSettings& settings);

/// Reads the fields present in `j` over `settings` (start from the class defaults); refuses
/// unknown fields and wrong types, naming "settings.FIELD" (ranges are check_effect's).
void settings_from_json(const nlohmann::json& j, fx::EffectSettings& settings);

}  // namespace neatfx::io
