// Historical markings derived from content, so that the same structure carries the same marking
// in every session, file and process, and effects bred apart can be crossed (NEAT Particles §VI).
// 64-bit hashed identities; why, and how old counter-numbered files migrate, is in
// docs/architecture.md ("Markings").
#pragma once

#include <cstdint>
#include <string_view>

#include "neat/genome.h"

namespace neatfx::neat {

/// The id of an input, bias or output node named `name` ("Px", "Vx", "bias"): the same name and
/// kind give the same id everywhere.
NodeId io_node_id(NodeKind kind, std::string_view name);

/// The innovation of a connection in -> out: a function of its endpoints alone.
Innovation connection_innovation(NodeId in, NodeId out);

/// The id of the node made by the k-th split (k = 0, 1, ...) of the connection `split`.
NodeId split_node_id(Innovation split, uint32_t k);

/// The id a new split of `split` gets in `genome`: split_node_id(split, k) for the smallest k the
/// genome does not hold yet (a lineage that split the connection before, re-enabled and splits it
/// again, makes a different node).
NodeId next_split_node_id(const Genome& genome, Innovation split);

/// A hidden node of an old (counter-numbered) file: `old_id` renamed within the namespace `salt`
/// (one per session file or effect file), so numbers that two sessions counted independently
/// never meet.
NodeId legacy_node_id(uint64_t salt, uint64_t old_id);

/// 64-bit FNV-1a of `text`, finalised (a salt from an id string).
uint64_t text_hash(std::string_view text);

/// Sets every connection's innovation to connection_innovation(in, out) and restores the sort
/// orders (after ids were renamed).
void remark_connections(Genome& genome);

}  // namespace neatfx::neat
