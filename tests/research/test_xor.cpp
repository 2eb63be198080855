// The XOR experiment (research/xor.h): short runs solve, and its fitness and solved test agree
// with a hand-wired network.
#include <gtest/gtest.h>

#include "research/xor.h"

using namespace neatfx;
using namespace neatfx::neat;

TEST(Xor, ShortRunsSolveAndTheWinnerReallySolves) {
    const auto settings = experiments::xor_settings();
    for (uint64_t seed : {1, 2, 3}) {
        const auto run = experiments::run_xor(seed, settings, 300);
        EXPECT_TRUE(run.solved) << "seed " << seed;
        EXPECT_GE(run.hidden_nodes, 1) << "XOR needs a hidden node";
        EXPECT_LE(run.evaluations, int64_t{300} * settings.population_size);
    }
}

TEST(Xor, FitnessAndSolvedAgreeOnHandWiredNetworks) {
    // The textbook XOR: h = x1 AND NOT x2 style weights, with NEAT's steep sigmoid.
    Genome g;
    g.hidden_activation = g.output_activation = Activation::Sigmoid;
    for (NodeId id : {0u, 1u}) g.add_node({id, NodeKind::Input, Activation::Sigmoid});
    g.add_node({2, NodeKind::Bias, Activation::Sigmoid});
    g.add_node({3, NodeKind::Output, Activation::Sigmoid});
    g.add_node({4, NodeKind::Hidden, Activation::Sigmoid});
    // h = OR(x1, x2) ... out = h AND NOT AND(x1, x2): out = 2h - 2*x1*x2 style with the bias.
    g.add_connection({0, 0, 3, 2.0, true});
    g.add_connection({1, 1, 3, 2.0, true});
    g.add_connection({2, 2, 3, -1.0, true});
    g.add_connection({3, 0, 4, 2.0, true});
    g.add_connection({4, 1, 4, 2.0, true});
    g.add_connection({5, 2, 4, -3.0, true});
    g.add_connection({6, 4, 3, -6.0, true});
    EXPECT_TRUE(experiments::xor_solved(g));
    EXPECT_GT(experiments::xor_fitness(g), 15.0);
    Genome no_hidden = g;
    for (auto& c : no_hidden.connections) c.enabled = c.in != 4 && c.out != 4;
    EXPECT_FALSE(experiments::xor_solved(no_hidden));
}
