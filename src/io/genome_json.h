// A genome as JSON (used by bench/genomes/ and, embedded, by the effect file). Strict: every
// field is checked, unknown fields are refused, and errors name the field ("genome.nodes[3].kind:
// ..."); the result also passes neat::check_genome. Format, version 1:
//
//   { "format": "neatfx.genome", "version": 1,
//     "hidden_activation": "tanh", "output_activation": "tanh", "per_node_activation": false,
//     "nodes": [ {"id": 0, "kind": "input"}, {"id": 11, "kind": "hidden", "activation": "sine"} ],
//     "connections": [ {"innovation": 0, "in": 0, "out": 5, "weight": 0.5, "enabled": true} ] }
//
// kind is input | bias | output | hidden; activation names are neat::activation_name's; a
// node's "activation" is optional on input (default tanh; written for every node so a round trip
// is exact) and only matters for hidden nodes with per_node_activation.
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

inline constexpr int kGenomeFormatVersion = 1;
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
