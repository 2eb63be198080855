// The effect file (`*.neatfx`): an fx::Effect plus its lineage and free metadata, as versioned,
// strictly validated JSON. The full format (every field, type, range, default, an example) is in
// docs/file-format.md. In short, version 1:
//
//   { "format":   {"name": "neatfx.effect", "version": 1},
//     "class":    "generic",
//     "settings": { "max_particles": 2000, ..., "shape": "sphere",
//                   "shape_size": {"x": 0.3, "y": 0.3, "z": 0.3}, ... },
//     "network":  { "inputs": ["Px", "Py", "Pz", "Dc"], "outputs": ["Vx", ..., "B"] },
//     "genome":   { genome_json's object (io/genome_json.h) },
//     "lineage":  { "id": "0123456789abcdef", "parents": [], "generation": 0 },
//     "metadata": { "name": "", "author": "", "notes": "" } }
//
// Rules (the loader): unknown keys are refused everywhere except top-level keys that begin with
// "x-", which are ignored (and not written back); missing settings fields take
// fx::default_settings(class); "lineage" and "metadata" (and each of their fields) are optional;
// everything else is required. The genome must be feed-forward (no cycles) and fit the layout of
// the class and options, and "network" must name that layout exactly. Errors name the field path
// ("genome.connections[3].weight: not a finite number"). Older versions load through
// migrate_effect_json (effect_file.cpp); a newer version is refused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "fx/effect.h"
#include "neat/random.h"

namespace neatfx::io {

/// Thrown for any bad effect file or failed save; what() = "field.path: reason" (load_effect and
/// save_effect prefix the file path).
struct EffectFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline constexpr int kEffectFormatVersion = 1;            ///< bump with a migration when the format changes
inline constexpr size_t kMaxEffectFileBytes = 16u << 20;  ///< bytes; larger files are refused before reading
inline constexpr size_t kMaxMetadataBytes = 64u << 10;    ///< bytes per metadata string (name, author, notes)
inline constexpr size_t kMaxIdBytes = 256;                ///< bytes per lineage id
inline constexpr size_t kMaxParents = 64;                 ///< lineage parents per effect

struct EffectMetadata {
    std::string name, author, notes;  ///< free UTF-8 text, each at most kMaxMetadataBytes

    friend bool operator==(const EffectMetadata&, const EffectMetadata&) = default;
};

struct EffectLineage {
    std::string id;                    ///< this effect's id ("" = none; new_effect_id makes one)
    std::vector<std::string> parents;  ///< ids of the effects it was bred from (0, 1 or 2)
    uint64_t generation = 0;           ///< 0 for a random effect, max(parents) + 1 for offspring

    friend bool operator==(const EffectLineage&, const EffectLineage&) = default;
};

struct EffectFile {
    fx::Effect effect;
    EffectMetadata metadata;
    EffectLineage lineage;

    friend bool operator==(const EffectFile&, const EffectFile&) = default;
};

/// The JSON object for `file` (format version kEffectFormatVersion), keys in a stable order.
nlohmann::json effect_to_json(const EffectFile& file);

/// Parses and validates a JSON object of any version up to kEffectFormatVersion (older ones
/// migrated); strict. Throws EffectFileError naming the field path.
EffectFile effect_from_json(const nlohmann::json& j);

/// Pretty JSON (2-space indent), keys in the order of docs/file-format.md (header, class,
/// settings, network, genome, lineage, metadata), trailing newline.
std::string effect_to_text(const EffectFile& file);

/// Parses and validates text; refuses text over kMaxEffectFileBytes before parsing and any
/// non-JSON or invalid content. Throws EffectFileError.
EffectFile effect_from_text(std::string_view text);

/// Reads and validates a file; its size is checked (<= kMaxEffectFileBytes) before reading.
/// Throws EffectFileError whose message begins with the path.
EffectFile load_effect(const std::filesystem::path& path);

/// Writes atomically: a temporary file in the same folder, flushed and fsync'ed, then renamed
/// over `path`. On failure (unwritable folder, full disk, path is a folder) throws EffectFileError
/// naming the path and leaves any old file intact.
void save_effect(const std::filesystem::path& path, const EffectFile& file);

/// A fresh lineage id: 16 lower-case hex digits from `rng`.
std::string new_effect_id(Rng& rng);

}  // namespace neatfx::io
