// A genome as JSON (bench/genomes/, and embedded in effect files). Strict: unknown fields are
// refused, errors name the field ("genome.nodes[3].kind: ..."), the result passes
// neat::check_genome. Version 2 writes ids as 16 hex digits; version 1 (small integers) still
// loads. The format is in docs/file-format.md ("genome").
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "neat/genome.h"

namespace neatfx::io {

/// Thrown for any malformed genome JSON; what() names the field.
struct GenomeJsonError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline constexpr int kGenomeFormatVersion = 2;  ///< written; 1 and 2 are read
inline constexpr size_t kMaxGenomeNodes = 100000;         ///< refuse larger genomes
inline constexpr size_t kMaxGenomeConnections = 1000000;  ///< refuse larger genomes
inline constexpr double kMaxGenomeWeight = 1e6;  ///< |weight| above this is refused (mutation clamps to 8)

/// The JSON object for a genome (the format above).
nlohmann::json genome_to_json(const neat::Genome& genome);

/// Parses and validates; `where` prefixes error messages, which name the field in file order
/// ("genome.connections[3].out: no node with id 99"). feed_forward: also refuse cycles.
neat::Genome genome_from_json(const nlohmann::json& j, const std::string& where = "genome",
                              bool feed_forward = false);

/// Reads a genome file; errors name the file and the field.
neat::Genome load_genome(const std::filesystem::path& path, bool feed_forward = false);

/// Writes a genome file atomically (temporary file, then rename), pretty-printed.
void save_genome(const std::filesystem::path& path, const neat::Genome& genome);

}  // namespace neatfx::io
