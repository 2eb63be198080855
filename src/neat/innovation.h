// Innovation history: historical markings for structural mutations (Stanley and Miikkulainen
// 2002, section 3.2). One history is shared by a population or an editor session. Within one
// generation the same structural mutation gets the same marking; a new generation forgets the
// generation's mutations, so the same mutation later gets new numbers (as the 2002 paper does).
#pragma once

#include <cstdint>
#include <map>
#include <utility>

#include "neat/genome.h"

namespace neatfx::neat {

struct SplitMarking {
    NodeId node = 0;            ///< the new hidden node
    Innovation in_to_new = 0;   ///< in -> new, weight 1
    Innovation new_to_out = 0;  ///< new -> out, the old weight
};

struct InnovationHistory {
    NodeId next_node_id = 0;
    Innovation next_innovation = 0;
    uint64_t generation = 0;
    /// This generation's add-connection mutations: (in, out) -> innovation.
    std::map<std::pair<NodeId, NodeId>, Innovation> connections;
    /// This generation's add-node mutations: split connection's innovation -> markings.
    std::map<Innovation, SplitMarking> splits;

    /// A history for genomes of this minimal layout: ids and innovations start after the
    /// minimal genome's fixed ones.
    static InnovationHistory for_layout(const MinimalLayout& layout);

    /// Marking for a new connection in -> out (the same pair this generation gets the same one).
    Innovation connection(NodeId in, NodeId out);

    /// Markings for splitting connection `split` (the same split this generation gets the same
    /// node and innovations). When `genome` already holds that node (the same connection split
    /// twice in one genome) fresh markings are made instead.
    SplitMarking split(const Genome& genome, Innovation split);

    /// Forgets this generation's mutations; counters keep counting.
    void new_generation();

    /// Makes sure later markings are above everything in `genome` (after loading a file).
    void reserve_above(const Genome& genome);
};

}  // namespace neatfx::neat
