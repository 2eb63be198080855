// Genome -> Program: pruning, ordering, disabled genes, recurrent edges, names.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "net/program.h"

namespace neatfx::net {
namespace {

using neat::Activation;
using neat::NodeKind;

/// Inputs 0,1; bias 2; output 3; hidden nodes added by the tests.
neat::Genome base_genome() {
    neat::Genome g;
    g.hidden_activation = Activation::Identity;
    g.output_activation = Activation::Identity;
    g.add_node({0, NodeKind::Input});
    g.add_node({1, NodeKind::Input});
    g.add_node({2, NodeKind::Bias});
    g.add_node({3, NodeKind::Output});
    return g;
}

void connect(neat::Genome& g, neat::Innovation inn, neat::NodeId in, neat::NodeId out, double w,
             bool enabled = true) {
    g.add_connection({inn, in, out, w, enabled});
}

std::vector<neat::NodeId> order_ids(const Program& p) {
    std::vector<neat::NodeId> ids;
    for (const auto& n : p.nodes) ids.push_back(n.node_id);
    return ids;
}

TEST(Program, PrunesDanglingAndUnreachedHiddenNodes) {
    neat::Genome g = base_genome();
    g.add_node({10, NodeKind::Hidden});  // dangling: fed by an input, feeds nothing
    g.add_node({11, NodeKind::Hidden});  // unreached: feeds the output, fed by nothing
    g.add_node({12, NodeKind::Hidden});  // live
    g.add_node({13, NodeKind::Hidden});  // isolated
    connect(g, 0, 0, 10, 1.0);
    connect(g, 1, 11, 3, 1.0);
    connect(g, 2, 1, 12, 1.0);
    connect(g, 3, 12, 3, 1.0);
    const Program p = compile(g);
    EXPECT_EQ(order_ids(p), (std::vector<neat::NodeId>{12, 3}));
    EXPECT_EQ(p.pruned_nodes, 3u);
    EXPECT_EQ(p.pruned_connections, 2u);
    EXPECT_EQ(p.num_edges(), 2u);
    EXPECT_EQ(p.num_inputs, 2u);
    EXPECT_TRUE(p.has_bias);
    EXPECT_EQ(p.num_values, 2u + 1u + 2u);
    const auto live = live_nodes(g);
    EXPECT_EQ(live, (std::vector<bool>{true, true, true, true, false, false, true, false}));
}

TEST(Program, OrdersByDepthThenIdAndGroupsEdgesByTarget) {
    neat::Genome g = base_genome();
    // Ids deliberately out of depth order: 50 is deep, 90 is shallow.
    g.add_node({50, NodeKind::Hidden});
    g.add_node({70, NodeKind::Hidden});
    g.add_node({90, NodeKind::Hidden});
    connect(g, 0, 0, 90, 0.5);
    connect(g, 1, 90, 50, 0.25);
    connect(g, 2, 1, 70, 2.0);
    connect(g, 3, 50, 3, -1.0);
    connect(g, 4, 70, 3, 3.0);
    connect(g, 5, 2, 50, 1.5);
    const Program p = compile(g);
    EXPECT_EQ(order_ids(p), (std::vector<neat::NodeId>{70, 90, 50, 3}));
    std::vector<uint32_t> depths;
    for (const auto& n : p.nodes) depths.push_back(n.depth);
    EXPECT_EQ(depths, (std::vector<uint32_t>{1, 1, 2, 3}));
    // Every source is an input/bias or computed earlier; edges of a node are contiguous.
    uint32_t next_edge = 0;
    for (const auto& n : p.nodes) {
        EXPECT_EQ(n.first_edge, next_edge);
        next_edge += n.num_edges;
        for (uint32_t e = n.first_edge; e < n.first_edge + n.num_edges; ++e) {
            EXPECT_LT(p.edge_source[e], n.index);
            EXPECT_EQ(p.edge_target[e], n.index);
        }
    }
    // Node 50's incoming edges go by genome node order, whatever their innovations: the bias
    // (a source node, before the hidden ones) then 90.
    const auto& n50 = p.nodes[2];
    ASSERT_EQ(n50.num_edges, 2u);
    EXPECT_EQ(p.edge_source[n50.first_edge], p.bias_index());
    EXPECT_EQ(p.value_node_id[p.edge_source[n50.first_edge + 1]], 90u);
    EXPECT_FLOAT_EQ(p.edge_weight[n50.first_edge + 1], 0.25f);
    EXPECT_EQ(p.output_index, (std::vector<uint32_t>{p.nodes[3].index}));
    EXPECT_EQ(p.num_state_slots, 0u);
}

TEST(Program, IgnoresDisabledConnections) {
    neat::Genome g = base_genome();
    g.add_node({10, NodeKind::Hidden});
    connect(g, 0, 0, 3, 1.0, /*enabled=*/false);
    connect(g, 1, 0, 10, 1.0, /*enabled=*/false);  // 10 is then unreached: pruned
    connect(g, 2, 10, 3, 1.0);
    connect(g, 3, 1, 3, 2.0);
    const Program p = compile(g);
    EXPECT_EQ(order_ids(p), (std::vector<neat::NodeId>{3}));
    ASSERT_EQ(p.num_edges(), 1u);
    EXPECT_EQ(p.edge_source[0], 1u);
    EXPECT_FLOAT_EQ(p.edge_weight[0], 2.0f);
}

TEST(Program, OutputWithoutInputsIsKept) {
    neat::Genome g = base_genome();
    g.add_node({4, NodeKind::Output});
    connect(g, 0, 0, 3, 1.0);
    const Program p = compile(g);
    EXPECT_EQ(p.num_outputs, 2u);
    EXPECT_EQ(order_ids(p), (std::vector<neat::NodeId>{3, 4}));
    EXPECT_EQ(p.nodes[1].num_edges, 0u);
}

TEST(Program, SelfLoopIsRecurrentWithOneStateSlot) {
    neat::Genome g = base_genome();
    g.add_node({10, NodeKind::Hidden});
    connect(g, 0, 0, 10, 1.0);
    connect(g, 1, 10, 10, 0.5);
    connect(g, 2, 10, 3, 1.0);
    const Program p = compile(g);
    EXPECT_EQ(p.num_state_slots, 1u);
    ASSERT_EQ(p.state_source.size(), 1u);
    EXPECT_EQ(p.value_node_id[p.state_source[0]], 10u);
    EXPECT_EQ(p.value_node_id[p.state_begin()], 10u);
    int recurrent = 0;
    for (uint32_t e = 0; e < p.num_edges(); ++e) recurrent += p.edge_is_recurrent(e) ? 1 : 0;
    EXPECT_EQ(recurrent, 1);
}

TEST(Program, BackEdgeOfACycleIsTheRecurrentOne) {
    neat::Genome g = base_genome();
    g.add_node({10, NodeKind::Hidden});
    g.add_node({11, NodeKind::Hidden});
    connect(g, 0, 0, 10, 1.0);
    connect(g, 1, 10, 11, 1.0);
    connect(g, 2, 11, 10, 0.5);  // closes the cycle: the back edge
    connect(g, 3, 11, 3, 1.0);
    const Program p = compile(g);
    EXPECT_EQ(order_ids(p), (std::vector<neat::NodeId>{10, 11, 3}));
    EXPECT_EQ(p.num_state_slots, 1u);
    EXPECT_EQ(p.value_node_id[p.state_source[0]], 11u);
    for (uint32_t e = 0; e < p.num_edges(); ++e)
        EXPECT_EQ(p.edge_is_recurrent(e), std::abs(p.edge_weight[e] - 0.5f) < 1e-6f) << e;
}

TEST(Program, NamesDefaultSetAndChecked) {
    neat::Genome g;
    for (neat::NodeId i = 0; i < 4; ++i) g.add_node({i, NodeKind::Input});
    g.add_node({4, NodeKind::Bias});
    for (neat::NodeId i = 5; i < 11; ++i) g.add_node({i, NodeKind::Output});
    Program p = compile(g);
    EXPECT_EQ(p.input_names.front(), "in0");
    EXPECT_EQ(p.output_names.back(), "out5");
    set_names(p, generic_names());
    EXPECT_EQ(p.input_names, (std::vector<std::string>{"Px", "Py", "Pz", "Dc"}));
    EXPECT_EQ(p.output_names[3], "R");
    EXPECT_THROW(set_names(p, default_names(3, 6)), std::invalid_argument);
    EXPECT_EQ(compile(g, generic_names()).output_names[0], "Vx");
}

TEST(Program, RejectsAnInvalidGenome) {
    neat::Genome g = base_genome();
    g.connections.push_back({0, 0, 99, 1.0, true});  // endpoint does not exist
    EXPECT_THROW(compile(g), std::invalid_argument);
}

}  // namespace
}  // namespace neatfx::net
