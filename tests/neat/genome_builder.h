// Hand-made genomes for the neat/ tests.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>
#include <tuple>

#include "neat/genome.h"

namespace neatfx::neat::testing {

/// Nodes: `inputs` inputs (ids 0..), then one output per id listed in `outputs`, hidden ids in
/// `hidden`; connections as (innovation, in, out, weight, enabled).
inline Genome make_genome(int inputs, std::initializer_list<NodeId> outputs,
                          std::initializer_list<NodeId> hidden,
                          std::initializer_list<std::tuple<Innovation, NodeId, NodeId, double, bool>> conns) {
    Genome g;
    for (int i = 0; i < inputs; ++i) g.add_node({static_cast<NodeId>(i), NodeKind::Input, Activation::Tanh});
    for (NodeId o : outputs) g.add_node({o, NodeKind::Output, Activation::Tanh});
    for (NodeId h : hidden) g.add_node({h, NodeKind::Hidden, Activation::Tanh});
    for (const auto& [innov, in, out, w, en] : conns) g.add_connection({innov, in, out, w, en});
    return g;
}

/// A minimal layout of `inputs` inputs "in0".. and `outputs` outputs "out0".., ids from the names.
inline MinimalLayout test_layout(int inputs, int outputs, bool bias = true) {
    std::vector<std::string> in, out;
    for (int i = 0; i < inputs; ++i) in.push_back("in" + std::to_string(i));
    for (int o = 0; o < outputs; ++o) out.push_back("out" + std::to_string(o));
    return MinimalLayout::named(in, out, bias);
}

}  // namespace neatfx::neat::testing
