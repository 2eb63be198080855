// Content-derived markings (neat/markings.h): the same structure gets the same marking in every
// genome, made whenever and wherever; different structures never share one.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "neat/crossover.h"
#include "neat/markings.h"
#include "neat/mutation.h"
#include "tests/neat/genome_builder.h"

using namespace neatfx;
using namespace neatfx::neat;
using neat::testing::test_layout;

TEST(Markings, InputAndOutputNodesAreNamedByTheirNamesAlone) {
    EXPECT_EQ(io_node_id(NodeKind::Input, "Px"), io_node_id(NodeKind::Input, "Px"));
    EXPECT_NE(io_node_id(NodeKind::Input, "Px"), io_node_id(NodeKind::Input, "Py"));
    EXPECT_NE(io_node_id(NodeKind::Input, "Size"), io_node_id(NodeKind::Output, "Size"));
    EXPECT_NE(io_node_id(NodeKind::Bias, "bias"), io_node_id(NodeKind::Input, "bias"));
}

TEST(Markings, AConnectionsInnovationIsAFunctionOfItsEndpoints) {
    EXPECT_EQ(connection_innovation(3, 9), connection_innovation(3, 9));
    EXPECT_NE(connection_innovation(3, 9), connection_innovation(9, 3));
    std::set<Innovation> seen;  // distinct endpoints: distinct innovations (no collision here)
    for (NodeId a = 0; a < 60; ++a)
        for (NodeId b = 0; b < 60; ++b) EXPECT_TRUE(seen.insert(connection_innovation(a, b)).second);
}

TEST(Markings, TheSameSplitMadeInTwoGenomesGetsTheSameNodeAndConnections) {
    Rng ra(1), rb(2);  // different weights, made apart
    Genome a = minimal_genome(test_layout(2, 1), Activation::Tanh, Activation::Tanh, 1.0, ra);
    Genome b = minimal_genome(test_layout(2, 1), Activation::Sine, Activation::Tanh, 1.0, rb);
    ASSERT_EQ(a.connections[0].innovation, b.connections[0].innovation);
    // Split the same connection in both, by hand: what mutate_add_node does.
    const Innovation split = a.connections[0].innovation;
    const NodeId na = next_split_node_id(a, split), nb = next_split_node_id(b, split);
    EXPECT_EQ(na, nb);
    EXPECT_EQ(na, split_node_id(split, 0));
}

TEST(Markings, SplittingAConnectionTheGenomeSplitBeforeMakesADifferentNode) {
    Rng rng(3);
    Genome g = minimal_genome(test_layout(1, 1, false), Activation::Tanh, Activation::Tanh, 1.0, rng);
    const Innovation only = g.connections[0].innovation;  // the one connection, in -> out
    ASSERT_TRUE(mutate_add_node(g, rng));
    EXPECT_GE(g.node_index(split_node_id(only, 0)), 0);
    // Were the old connection re-enabled and split again, its node would be the second split's.
    EXPECT_EQ(next_split_node_id(g, only), split_node_id(only, 1));
    EXPECT_NE(split_node_id(only, 1), split_node_id(only, 0));
}

TEST(Markings, IndependentLineagesThatGrowTheSameStructureAlignInCrossover) {
    // Two lineages from different seeds, each mutated 200 times: every gene they share by
    // endpoints carries one innovation, and every innovation means one pair of endpoints.
    MutationSettings s;
    s.add_node_prob = 0.2;
    s.add_connection_prob = 0.4;
    Genome lineage[2];
    for (int k = 0; k < 2; ++k) {
        Rng rng(100 + k);
        lineage[k] = minimal_genome(test_layout(3, 2), Activation::Tanh, Activation::Tanh, 1.0, rng);
        for (int i = 0; i < 200; ++i) mutate(lineage[k], s, rng);
    }
    std::map<Innovation, std::pair<NodeId, NodeId>> meaning;
    size_t shared = 0;
    for (const Genome& g : lineage)
        for (const auto& c : g.connections) {
            const auto [it, fresh] = meaning.try_emplace(c.innovation, c.in, c.out);
            if (!fresh) {
                ++shared;
                EXPECT_EQ(it->second, std::make_pair(c.in, c.out)) << "one marking, two structures";
            }
        }
    EXPECT_GT(shared, 20u);  // the minimal genes at least, and the splits both made of them
    Rng rng(5);
    const Genome child = crossover(lineage[0], 0.0, lineage[1], 0.0, CrossoverSettings{}, rng);
    EXPECT_EQ(check_genome(child, true), "");
}

TEST(Markings, LegacyIdsOfTwoNamespacesNeverMeet) {
    EXPECT_EQ(legacy_node_id(1, 12), legacy_node_id(1, 12));
    EXPECT_NE(legacy_node_id(1, 12), legacy_node_id(2, 12));
    EXPECT_NE(legacy_node_id(1, 12), legacy_node_id(1, 13));
}
