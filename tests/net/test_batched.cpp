// The batched SIMD evaluator against the reference evaluator: 1,000+ random genomes (every
// activation, hidden nodes, disabled genes, per-node activations, recurrent edges), several
// activations in a row (state carried), odd particle counts, 1 and 2 threads; and the result is
// bit-for-bit independent of the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "hwy/targets.h"
#include "net/batched.h"
#include "net/reference.h"
#include "random_genome.h"

namespace neatfx::net {
namespace {

/// Owns the columns of one batch.
struct Columns {
    std::vector<std::vector<float>> in, out, state;
    std::vector<const float*> in_ptr;
    std::vector<float*> out_ptr, state_ptr;

    Columns(const Program& p, size_t count)
        : in(p.num_inputs, std::vector<float>(count)),
          out(p.num_outputs, std::vector<float>(count, -7.0f)),
          state(p.num_state_slots, std::vector<float>(count, 0.0f)) {
        for (auto& c : in) in_ptr.push_back(c.data());
        for (auto& c : out) out_ptr.push_back(c.data());
        for (auto& c : state) state_ptr.push_back(c.data());
    }
    BatchIO io() const { return {in_ptr, out_ptr, state_ptr}; }
};

/// Uniform inputs in [-3, 3], now and then a hostile value.
void fill_inputs(Columns& c, Rng& rng) {
    const float specials[] = {std::numeric_limits<float>::quiet_NaN(),
                              std::numeric_limits<float>::infinity(),
                              -std::numeric_limits<float>::infinity(), 1e30f, -1e30f, 0.0f};
    for (auto& col : c.in)
        for (auto& x : col)
            x = rng.chance(0.01) ? specials[rng.below(6)] : static_cast<float>(rng.uniform(-3, 3));
}

bool close(float batched, float reference) {
    const float diff = std::fabs(batched - reference);
    return diff <= 1e-5f || diff <= 1e-4f * std::fabs(reference);
}

const size_t kCounts[] = {1, 3, 15, 16, 17, 63, 64, 65, 127, 200, 511, 512, 513, 1000, 1537};

/// What the random genomes exercised.
struct Coverage {
    int recurrent = 0;       ///< programs with state slots
    int hidden = 0;          ///< programs with at least one live hidden node
    size_t compared = 0;     ///< output values compared
};

/// Runs `genomes` random genomes for `steps` activations each; returns the number of values
/// that were not exactly equal (all must be within the tolerance).
size_t check_equivalence(uint64_t seed, int genomes, int steps, Coverage* coverage = nullptr) {
    Rng rng(seed);
    ThreadPool pool2(2);
    size_t inexact = 0;
    for (int gi = 0; gi < genomes; ++gi) {
        test::RandomGenomeSpec spec;
        spec.feed_forward = rng.chance(0.3);
        const neat::Genome g = test::random_genome(rng, spec);
        const Program p = compile(g);
        const size_t count = kCounts[rng.below(std::size(kCounts))];
        Columns ref(p, count), bat(p, count);
        BatchedNetwork net(p);
        ThreadPool* pool = (gi % 2) ? &pool2 : nullptr;
        if (coverage) {
            coverage->recurrent += p.num_state_slots > 0 ? 1 : 0;
            coverage->hidden += p.nodes.size() > p.num_outputs ? 1 : 0;
            coverage->compared += size_t(steps) * count * p.num_outputs;
        }
        for (int step = 0; step < steps; ++step) {
            fill_inputs(ref, rng);
            bat.in = ref.in;  // same values, bat's pointers stay valid (same sizes)
            reference_evaluate(p, ref.io(), count);
            net.evaluate(bat.io(), count, pool);
            for (uint32_t o = 0; o < p.num_outputs; ++o)
                for (size_t i = 0; i < count; ++i) {
                    const float b = bat.out[o][i], r = ref.out[o][i];
                    EXPECT_TRUE(std::isfinite(b));
                    if (!close(b, r)) {
                        ADD_FAILURE() << "genome " << gi << " step " << step << " output " << o
                                      << " particle " << i << ": batched " << b
                                      << " reference " << r;
                        return inexact + 1;
                    }
                    inexact += (b == r) ? 0 : 1;
                }
            for (uint32_t k = 0; k < p.num_state_slots; ++k)
                for (size_t i = 0; i < count; ++i)
                    if (!close(bat.state[k][i], ref.state[k][i])) {
                        ADD_FAILURE() << "genome " << gi << " state " << k << " particle " << i;
                        return inexact + 1;
                    }
        }
    }
    return inexact;
}

TEST(Batched, EqualsReferenceOnThousandRandomGenomes) {
    Coverage cov;
    const size_t inexact = check_equivalence(2024, 1200, 3, &cov);
    // Within tolerance is the requirement; the design gives exact equality (same operations).
    EXPECT_EQ(inexact, 0u);
    EXPECT_GE(cov.recurrent, 300);
    EXPECT_GE(cov.hidden, 600);
    EXPECT_GE(cov.compared, 1000000u);
    RecordProperty("recurrent_programs", cov.recurrent);
    RecordProperty("programs_with_hidden_nodes", cov.hidden);
    RecordProperty("values_compared", std::to_string(cov.compared));
}

TEST(Batched, EqualsReferenceOnEveryHighwayTarget) {
    for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        SCOPED_TRACE(hwy::TargetName(target));
        EXPECT_EQ(check_equivalence(99 + static_cast<uint64_t>(target % 1000), 150, 2), 0u);
    }
    hwy::SetSupportedTargetsForTest(0);
}

TEST(Batched, ResultIsBitIdenticalForAnyThreadCount) {
    Rng rng(5);
    ThreadPool pool2(2), pool3(3), pool7(7);
    for (int gi = 0; gi < 40; ++gi) {
        const neat::Genome g = test::random_genome(rng);
        const Program p = compile(g);
        const size_t count = 20000 + rng.below(3000);
        Columns a(p, count), b(p, count), c(p, count), d(p, count);
        fill_inputs(a, rng);
        b.in = c.in = d.in = a.in;
        BatchedNetwork net(p);
        for (int step = 0; step < 2; ++step) {
            net.evaluate(a.io(), count, nullptr);
            net.evaluate(b.io(), count, &pool2);
            net.evaluate(c.io(), count, &pool3);
            net.evaluate(d.io(), count, &pool7);
        }
        for (uint32_t o = 0; o < p.num_outputs; ++o) {
            ASSERT_EQ(std::memcmp(a.out[o].data(), b.out[o].data(), count * 4), 0);
            ASSERT_EQ(std::memcmp(a.out[o].data(), c.out[o].data(), count * 4), 0);
            ASSERT_EQ(std::memcmp(a.out[o].data(), d.out[o].data(), count * 4), 0);
        }
        for (uint32_t k = 0; k < p.num_state_slots; ++k)
            ASSERT_EQ(std::memcmp(a.state[k].data(), d.state[k].data(), count * 4), 0);
    }
}

TEST(Batched, ColumnsOutOfCacheGiveTheSameResultAsInCache) {
    // One evaluation over columns too large for the caches prefetches a block ahead, and one
    // with io.prefetch fetches the caller's columns: bit for bit what evaluating the same
    // particles in cache-sized pieces gives.
    Rng rng(17);
    ThreadPool pool2(2);
    for (int gi = 0; gi < 3; ++gi) {
        const Program p = compile(test::random_genome(rng));
        const size_t columns = p.num_inputs + p.num_outputs + p.num_state_slots;
        size_t count = 1000;
        while (!streams_from_memory(count * columns * sizeof(float))) count *= 2;
        count += 1234;  // a partial last block
        const size_t piece = 4096;
        ASSERT_FALSE(streams_from_memory(piece * columns * sizeof(float)));
        Columns whole(p, count), pieces(p, count);
        fill_inputs(whole, rng);
        pieces.in = whole.in;
        BatchedNetwork a(p), b(p);
        for (int step = 0; step < 2; ++step) {
            a.evaluate(whole.io(), count, gi == 1 ? &pool2 : nullptr);
            for (size_t at = 0; at < count; at += piece) {
                std::vector<const float*> in;
                std::vector<float*> out, state;
                for (auto& c : pieces.in) in.push_back(c.data() + at);
                for (auto& c : pieces.out) out.push_back(c.data() + at);
                for (auto& c : pieces.state) state.push_back(c.data() + at);
                const size_t n = std::min(piece, count - at);
                std::vector<const float*> next;  // the next piece's inputs, as a caller would
                if (at + piece < count)
                    for (auto& c : pieces.in) next.push_back(c.data() + at + piece);
                b.evaluate({in, out, state, next, std::min(piece, count - std::min(count, at + piece))}, n);
            }
        }
        for (uint32_t o = 0; o < p.num_outputs; ++o)
            ASSERT_EQ(std::memcmp(whole.out[o].data(), pieces.out[o].data(), count * 4), 0) << o;
        for (uint32_t k = 0; k < p.num_state_slots; ++k)
            ASSERT_EQ(std::memcmp(whole.state[k].data(), pieces.state[k].data(), count * 4), 0) << k;
    }
}

TEST(Batched, ZeroCountTouchesNothingAndBlockIsChunkMultiple) {
    Rng rng(11);
    const Program p = compile(test::random_genome(rng));
    Columns c(p, 4);
    BatchedNetwork net(p);
    net.evaluate(c.io(), 0);
    for (const auto& col : c.out)
        for (float x : col) EXPECT_EQ(x, -7.0f);
    EXPECT_EQ(net.block_lanes() % 64, 0u);
    EXPECT_GE(net.block_lanes(), 128u);
    EXPECT_LE(net.block_lanes(), 1024u);
}

/// in -> two tanh hidden nodes (weight 1 and -1) -> the output, each hidden weighted `w`.
neat::Genome saturating_genome(double w, neat::Activation output) {
    neat::Genome g;
    g.nodes = {{0, neat::NodeKind::Input}, {1, neat::NodeKind::Bias}, {2, neat::NodeKind::Output},
               {3, neat::NodeKind::Hidden}, {4, neat::NodeKind::Hidden}};
    g.connections = {{0, 0, 3, 1.0}, {1, 0, 4, -1.0}, {2, 3, 2, w}, {3, 4, 2, -w}};
    g.output_activation = output;
    return g;
}

TEST(Batched, NodesLeftUnclampedByTheRangeAnalysisEqualTheReference) {
    // The batched evaluator leaves out the input clamp of a node whose sum is bounded within it
    // (hidden tanh nodes bounded by 1, weights summing to 9.0 < 9.1 for a tanh output, 63.8 < 64
    // for identity). Saturated hidden nodes put the sums at those bounds; just past them
    // (9.2, 64.2) the clamp is kept and acts. Either way the result is the reference's, bit for bit.
    const float huge = std::numeric_limits<float>::infinity();
    for (const auto& [w, act] : {std::pair{4.5, neat::Activation::Tanh}, std::pair{4.6, neat::Activation::Tanh},
                                 std::pair{31.9, neat::Activation::Identity},
                                 std::pair{32.1, neat::Activation::Identity}}) {
        const Program p = compile(saturating_genome(w, act));
        const size_t count = 67;
        Columns ref(p, count), bat(p, count);
        for (size_t i = 0; i < count; ++i)
            ref.in[0][i] = bat.in[0][i] = i % 3 == 0 ? huge : (i % 3 == 1 ? -1e30f : static_cast<float>(i) - 33.0f);
        reference_evaluate(p, ref.io(), count);
        BatchedNetwork(p).evaluate(bat.io(), count);
        EXPECT_EQ(std::memcmp(ref.out[0].data(), bat.out[0].data(), count * sizeof(float)), 0)
            << "weight " << w << ", output " << neat::activation_name(act);
        // The saturated particles reach the bound: tanh(9) < 1, identity 63.8 (clamped: 64).
        EXPECT_NEAR(std::fabs(bat.out[0][0]), act == neat::Activation::Tanh ? std::tanh(2 * w) : std::min(2 * w, 64.0), 1e-5);
    }
}

}  // namespace
}  // namespace neatfx::net
