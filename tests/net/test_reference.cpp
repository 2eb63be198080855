// The reference evaluator against hand calculations (recurrent state semantics); its comparison
// with the per-sample graph walk is in tests/research/test_graph_walk.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "net/activation.h"
#include "net/reference.h"
#include "random_genome.h"

namespace neatfx::net {
namespace {

using neat::Activation;
using neat::NodeKind;

TEST(Reference, SelfLoopReadsThePreviousActivation) {
    // in -> h (w 1), h -> h (w 0.5), h -> out (w 2); identity everywhere, no bias.
    neat::Genome g;
    g.hidden_activation = g.output_activation = Activation::Identity;
    g.add_node({0, NodeKind::Input, Activation::Identity});
    g.add_node({1, NodeKind::Output, Activation::Identity});
    g.add_node({2, NodeKind::Hidden, Activation::Identity});
    g.add_connection({0, 0, 2, 1.0, true});
    g.add_connection({1, 2, 2, 0.5, true});
    g.add_connection({2, 2, 1, 2.0, true});
    const Program p = compile(g);
    ASSERT_EQ(p.num_state_slots, 1u);
    std::vector<float> values(p.num_values), state(1, 0.0f), out(1);
    // h_t = x_t + 0.5 h_{t-1}, out_t = 2 h_t.
    const float xs[] = {1.0f, 1.0f, 1.0f, -2.0f, 0.0f};
    float h = 0.0f;
    for (float x : xs) {
        const float in[] = {x};
        reference_activate(p, in, out, state, values);
        h = x + 0.5f * h;
        EXPECT_FLOAT_EQ(out[0], 2.0f * h);
        EXPECT_FLOAT_EQ(state[0], h);
    }
}

TEST(Reference, CycleDelaysOnlyTheBackEdge) {
    // in -> a -> b -> out, b -> a (w -0.5, the back edge); tanh hidden, identity output.
    neat::Genome g;
    g.hidden_activation = Activation::Tanh;
    g.output_activation = Activation::Identity;
    g.add_node({0, NodeKind::Input, Activation::Identity});
    g.add_node({1, NodeKind::Output, Activation::Identity});
    g.add_node({2, NodeKind::Hidden, Activation::Tanh});
    g.add_node({3, NodeKind::Hidden, Activation::Tanh});
    g.add_connection({0, 0, 2, 1.5, true});
    g.add_connection({1, 2, 3, 1.0, true});
    g.add_connection({2, 3, 1, 1.0, true});
    g.add_connection({3, 3, 2, -0.5, true});
    const Program p = compile(g);
    ASSERT_EQ(p.num_state_slots, 1u);
    std::vector<float> values(p.num_values), state(1, 0.0f), out(1);
    double b_prev = 0.0;
    for (int t = 0; t < 6; ++t) {
        const float in[] = {0.8f};
        reference_activate(p, in, out, state, values);
        const double a = std::tanh(1.5 * 0.8 - 0.5 * b_prev);
        const double b = std::tanh(a);
        EXPECT_NEAR(out[0], b, 2e-6) << "t=" << t;  // a signal crosses a->b->out at once
        b_prev = b;
    }
}

}  // namespace
}  // namespace neatfx::net
