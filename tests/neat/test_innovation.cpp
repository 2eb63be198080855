#include <gtest/gtest.h>

#include "neat/innovation.h"
#include "neat/mutation.h"
#include "tests/neat/genome_builder.h"

using namespace neatfx;
using namespace neatfx::neat;

TEST(Innovation, SameConnectionInOneGenerationGetsTheSameNumber) {
    auto h = InnovationHistory::for_layout({2, 1, true});
    EXPECT_EQ(h.next_innovation, 3u);
    EXPECT_EQ(h.next_node_id, 4u);
    const Innovation first = h.connection(0, 5);
    EXPECT_EQ(h.connection(0, 5), first);
    EXPECT_NE(h.connection(1, 5), first);
}

TEST(Innovation, SameConnectionInALaterGenerationGetsANewNumber) {
    auto h = InnovationHistory::for_layout({2, 1, true});
    const Innovation first = h.connection(0, 5);
    h.new_generation();
    const Innovation later = h.connection(0, 5);
    EXPECT_NE(later, first);
    EXPECT_GT(later, first);
}

TEST(Innovation, SameSplitInOneGenerationGetsTheSameNodeAndNumbers) {
    auto h = InnovationHistory::for_layout({2, 1, true});
    Rng rng(3);
    const Genome parent = minimal_genome({2, 1, true}, Activation::Tanh, Activation::Tanh, 1.0, rng);
    const SplitMarking a = h.split(parent, 1);
    const SplitMarking b = h.split(parent, 1);
    EXPECT_EQ(a.node, b.node);
    EXPECT_EQ(a.in_to_new, b.in_to_new);
    EXPECT_EQ(a.new_to_out, b.new_to_out);
    const SplitMarking other = h.split(parent, 2);
    EXPECT_NE(other.node, a.node);
    h.new_generation();
    EXPECT_NE(h.split(parent, 1).node, a.node);
}

TEST(Innovation, TwoGenomesSplittingTheSameGeneShareTheMarkings) {
    auto h = InnovationHistory::for_layout({2, 1, true});
    Rng rng(11);
    Genome a = minimal_genome({2, 1, true}, Activation::Tanh, Activation::Tanh, 1.0, rng);
    Genome b = minimal_genome({2, 1, true}, Activation::Tanh, Activation::Tanh, 1.0, rng);
    // Disable all but gene 0 in both, so add-node must split gene 0.
    for (Genome* g : {&a, &b})
        for (auto& c : g->connections) c.enabled = c.innovation == 0;
    ASSERT_TRUE(mutate_add_node(a, h, rng));
    ASSERT_TRUE(mutate_add_node(b, h, rng));
    ASSERT_EQ(a.connections.size(), b.connections.size());
    for (size_t i = 0; i < a.connections.size(); ++i)
        EXPECT_EQ(a.connections[i].innovation, b.connections[i].innovation);
    EXPECT_EQ(a.nodes.back().id, b.nodes.back().id);
}

TEST(Innovation, ResplittingARenabledGeneInOneGenomeMakesFreshMarkings) {
    auto h = InnovationHistory::for_layout({1, 1, false});
    Rng rng(2);
    Genome g = minimal_genome({1, 1, false}, Activation::Tanh, Activation::Tanh, 1.0, rng);
    ASSERT_TRUE(mutate_add_node(g, h, rng));
    g.connections[0].enabled = true;  // a toggle re-enabled the split gene
    for (size_t i = 1; i < g.connections.size(); ++i) g.connections[i].enabled = false;
    ASSERT_TRUE(mutate_add_node(g, h, rng));
    EXPECT_EQ(g.num_hidden(), 2);
    EXPECT_EQ(check_genome(g, true), "");
}

TEST(Innovation, ReserveAboveMovesCountersPastALoadedGenome) {
    InnovationHistory h;
    const Genome g = neat::testing::make_genome(1, {1}, {40}, {{0, 0, 40, 1.0, true}, {77, 40, 1, 1.0, true}});
    h.reserve_above(g);
    EXPECT_EQ(h.next_node_id, 41u);
    EXPECT_EQ(h.next_innovation, 78u);
}
