#include <gtest/gtest.h>

#include "neat/mutation.h"
#include "tests/neat/genome_builder.h"

using namespace neatfx;
using namespace neatfx::neat;
using neat::testing::test_layout;

namespace {
Genome minimal(Rng& rng) { return minimal_genome(test_layout(2, 1, true), Activation::Tanh, Activation::Tanh, 1.0, rng); }
}  // namespace

TEST(Mutation, AddNodeSplitsWithWeightOneInAndOldWeightOut) {
    Rng rng(4);
    Genome g = minimal(rng);
    const Genome before = g;
    ASSERT_TRUE(mutate_add_node(g, rng));
    ASSERT_EQ(g.num_hidden(), 1);
    const NodeId hidden = g.nodes.back().id;
    ASSERT_EQ(g.connections.size(), before.connections.size() + 2);
    const ConnectionGene* old = nullptr;
    for (const auto& c : g.connections)
        if (!c.enabled) old = &c;
    ASSERT_NE(old, nullptr);
    EXPECT_EQ(hidden, split_node_id(old->innovation, 0));
    const ConnectionGene& in_new = g.connections[g.connection_index(connection_innovation(old->in, hidden))];
    const ConnectionGene& new_out = g.connections[g.connection_index(connection_innovation(hidden, old->out))];
    EXPECT_EQ(in_new.in, old->in);
    EXPECT_EQ(in_new.out, hidden);
    EXPECT_EQ(in_new.weight, 1.0);
    EXPECT_EQ(new_out.in, hidden);
    EXPECT_EQ(new_out.out, old->out);
    EXPECT_EQ(new_out.weight, old->weight);
    EXPECT_TRUE(in_new.enabled && new_out.enabled);
}

TEST(Mutation, AddConnectionNeverDuplicatesAndNeverFeedsAnInput) {
    Rng rng(9);
    Genome g = minimal(rng);
    MutationSettings s;
    for (int i = 0; i < 5; ++i) mutate_add_node(g, rng);
    for (int i = 0; i < 200; ++i) mutate_add_connection(g, s, rng);
    EXPECT_EQ(check_genome(g, true), "");
    // Fully connected now: another add finds nothing.
    for (int i = 0; i < 50; ++i) s.add_connection_tries = 1000, mutate_add_connection(g, s, rng);
    EXPECT_EQ(check_genome(g, true), "");
}

TEST(Mutation, FeedForwardNeverCreatesACycleOverManyMutations) {
    MutationSettings s;
    s.feed_forward = true;
    s.add_node_prob = 0.2;
    s.add_connection_prob = 0.5;
    s.toggle_enable_prob = 0.3;
    for (uint64_t seed = 0; seed < 40; ++seed) {
        Rng rng(seed);
        Genome g = minimal_genome(test_layout(4, 6, true), Activation::Tanh, Activation::Tanh, 1.0, rng);
        for (int step = 0; step < 150; ++step) {
            mutate(g, s, rng);
            ASSERT_FALSE(has_cycle(g)) << "seed " << seed << " step " << step;
        }
        EXPECT_EQ(check_genome(g, true), "");
        EXPECT_GT(g.num_hidden(), 0);
    }
}

TEST(Mutation, RecurrentModeMayCreateCycles) {
    MutationSettings s;
    s.feed_forward = false;
    bool any_cycle = false;
    for (uint64_t seed = 0; seed < 20 && !any_cycle; ++seed) {
        Rng rng(seed);
        Genome g = minimal_genome(test_layout(2, 2, true), Activation::Tanh, Activation::Tanh, 1.0, rng);
        for (int i = 0; i < 4; ++i) mutate_add_node(g, rng);
        for (int i = 0; i < 40; ++i) mutate_add_connection(g, s, rng);
        EXPECT_EQ(check_genome(g, false), "");
        any_cycle = has_cycle(g);
    }
    EXPECT_TRUE(any_cycle);
}

TEST(Mutation, WeightsStayWithinTheLimit) {
    Rng rng(3);
    Genome g = minimal(rng);
    MutationSettings s;
    s.weight_perturb_power = 100.0;
    for (int i = 0; i < 100; ++i) mutate_weights(g, s, rng);
    for (const auto& c : g.connections) EXPECT_LE(std::abs(c.weight), s.weight_limit);
}

TEST(Mutation, ActivationChangePicksAnotherAllowedFunction) {
    Rng rng(5);
    Genome g = minimal(rng);
    MutationSettings s;
    s.allowed_activations = {Activation::Tanh, Activation::Sine};
    ASSERT_TRUE(mutate_activation(g, s, rng));
    EXPECT_EQ(g.hidden_activation, Activation::Sine);
    ASSERT_TRUE(mutate_activation(g, s, rng));
    EXPECT_EQ(g.hidden_activation, Activation::Tanh);
}

TEST(Mutation, PerNodeActivationChangesOnlyTheChosenHiddenNode) {
    Rng rng(6);
    Genome g = minimal(rng);
    g.per_node_activation = true;
    mutate_add_node(g, rng);
    MutationSettings s;
    s.allowed_activations = {Activation::Tanh, Activation::Gaussian};
    ASSERT_TRUE(mutate_node_activation(g, s, rng));
    EXPECT_EQ(g.nodes.back().activation, Activation::Gaussian);
    EXPECT_EQ(g.hidden_activation, Activation::Tanh);
}

TEST(Mutation, OutputActivationChangePicksAnotherFunctionForEveryOutput) {
    Rng rng(7);
    Genome g = minimal_genome(test_layout(2, 3, true), Activation::Sine, Activation::Sine, 1.0, rng);
    MutationSettings s;
    s.allowed_activations = {Activation::Sine, Activation::Tanh};
    ASSERT_TRUE(mutate_output_activation(g, s, rng));
    EXPECT_EQ(g.output_activation, Activation::Tanh);
    EXPECT_EQ(g.hidden_activation, Activation::Sine);
    for (const auto& n : g.nodes)
        if (n.kind == NodeKind::Output) EXPECT_EQ(n.activation, Activation::Tanh);
    s.allowed_activations = {Activation::Tanh};
    EXPECT_FALSE(mutate_output_activation(g, s, rng));  // no other function to pick
}

TEST(Mutation, AtRateOneEveryMutationGivesTheOutputsAnotherFunction) {
    MutationSettings s;
    s.output_activation_prob = 1.0;
    s.add_node_prob = 0.3;
    Rng rng(8);
    Genome g = minimal(rng);
    for (int k = 0; k < 50; ++k) {
        const Activation before = g.output_activation;
        const Activation hidden = g.hidden_activation;
        mutate(g, s, rng);
        EXPECT_NE(g.output_activation, before);
        EXPECT_EQ(g.hidden_activation, hidden);  // activation_change_prob is 0
        EXPECT_EQ(check_genome(g, true), "");
    }
}
