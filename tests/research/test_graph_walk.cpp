// The per-sample graph walk (research/graph_walk.h) against the core's reference evaluator on
// random feed-forward genomes: the same outputs, bit for bit.
#include <gtest/gtest.h>

#include <vector>

#include "net/program.h"
#include "net/reference.h"
#include "research/graph_walk.h"
#include "tests/net/random_genome.h"

namespace neatfx::net {
namespace {

TEST(GraphWalk, EqualsTheReferenceEvaluatorOnFeedForwardGenomes) {
    Rng rng(7);
    test::RandomGenomeSpec spec;
    spec.feed_forward = true;
    for (int gi = 0; gi < 300; ++gi) {
        const neat::Genome g = test::random_genome(rng, spec);
        const Program p = compile(g);
        const GraphWalkNetwork walk = GraphWalkNetwork::build(g);
        ASSERT_EQ(p.num_state_slots, 0u);
        std::vector<float> values(p.num_values), walk_values(walk.num_values);
        std::vector<float> in(p.num_inputs), out(p.num_outputs), walk_out(p.num_outputs);
        for (int s = 0; s < 20; ++s) {
            for (auto& x : in) x = static_cast<float>(rng.uniform(-2.0, 2.0));
            reference_activate(p, in, out, {}, values);
            walk.activate(in, walk_out, walk_values);
            for (uint32_t o = 0; o < p.num_outputs; ++o)
                ASSERT_EQ(out[o], walk_out[o]) << "genome " << gi << " output " << o;
        }
    }
}

}  // namespace
}  // namespace neatfx::net
