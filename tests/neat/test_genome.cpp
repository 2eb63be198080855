#include <gtest/gtest.h>

#include "neat/genome.h"
#include "neat/random.h"
#include "tests/neat/genome_builder.h"

using namespace neatfx;
using namespace neatfx::neat;
using neat::testing::test_layout;
using neat::testing::make_genome;

TEST(Genome, MinimalGenomeConnectsEveryInputAndTheBiasToEveryOutput) {
    Rng rng(1);
    const Genome g = minimal_genome(test_layout(4, 6, true), Activation::Tanh, Activation::Tanh, 1.0, rng);
    EXPECT_EQ(g.num_inputs(), 4);
    EXPECT_EQ(g.count(NodeKind::Bias), 1);
    EXPECT_EQ(g.num_outputs(), 6);
    EXPECT_EQ(g.num_hidden(), 0);
    ASSERT_EQ(g.connections.size(), 5u * 6u);
    for (const auto& c : g.connections) {
        EXPECT_LE(std::abs(c.weight), 1.0);
        EXPECT_TRUE(c.enabled);
    }
    EXPECT_EQ(check_genome(g, true), "");
}

TEST(Genome, MinimalGenomesOfOneLayoutAlignGeneByGene) {
    Rng rng(7);
    const Genome a = minimal_genome(test_layout(3, 2, true), Activation::Tanh, Activation::Tanh, 1.0, rng);
    const Genome b = minimal_genome(test_layout(3, 2, true), Activation::Sine, Activation::Tanh, 1.0, rng);
    ASSERT_EQ(a.connections.size(), b.connections.size());
    for (size_t i = 0; i < a.connections.size(); ++i) {
        EXPECT_EQ(a.connections[i].innovation, b.connections[i].innovation);
        EXPECT_EQ(a.connections[i].in, b.connections[i].in);
        EXPECT_EQ(a.connections[i].out, b.connections[i].out);
    }
    EXPECT_NE(genome_hash(a), genome_hash(b));
}

TEST(Genome, DetectsCyclesIncludingSelfLoopsAndDisabledGenes) {
    // 0 -> 5 -> 6 -> 2 (output), with 6 -> 5 disabled.
    const Genome g = make_genome(2, {2}, {5, 6},
                                 {{0, 0, 5, 1.0, true}, {1, 5, 6, 1.0, true}, {2, 6, 2, 1.0, true},
                                  {3, 6, 5, 1.0, false}});
    EXPECT_TRUE(has_cycle(g));
    EXPECT_TRUE(creates_cycle(g, 5, 5));
    const Genome acyclic = make_genome(2, {2}, {5, 6},
                                       {{0, 0, 5, 1.0, true}, {1, 5, 6, 1.0, true}, {2, 6, 2, 1.0, true}});
    EXPECT_FALSE(has_cycle(acyclic));
    EXPECT_TRUE(creates_cycle(acyclic, 6, 5));
    EXPECT_TRUE(creates_cycle(acyclic, 2, 0));
    EXPECT_FALSE(creates_cycle(acyclic, 0, 6));
    EXPECT_NE(check_genome(g, true), "");
    EXPECT_EQ(check_genome(g, false), "");
}

TEST(Genome, CheckRejectsDanglingEndsDuplicatesAndNonFiniteWeights) {
    EXPECT_NE(check_genome(make_genome(1, {1}, {}, {{0, 0, 9, 1.0, true}}), false).find("does not exist"),
              std::string::npos);
    EXPECT_NE(check_genome(make_genome(1, {1}, {}, {{0, 0, 1, 1.0, true}, {1, 0, 1, 2.0, true}}), false)
                  .find("duplicates"),
              std::string::npos);
    EXPECT_NE(check_genome(make_genome(1, {1}, {}, {{0, 0, 1, std::nan(""), true}}), false).find("finite"),
              std::string::npos);
    EXPECT_NE(check_genome(make_genome(2, {2}, {}, {{0, 2, 0, 1.0, true}}), false).find("input"),
              std::string::npos);
}

TEST(Genome, HashChangesWithAnyGeneField) {
    const Genome base = make_genome(1, {1}, {}, {{0, 0, 1, 0.5, true}});
    Genome w = base;
    w.connections[0].weight = 0.5000001;
    Genome e = base;
    e.connections[0].enabled = false;
    Genome a = base;
    a.hidden_activation = Activation::Sine;
    EXPECT_EQ(genome_hash(base), genome_hash(make_genome(1, {1}, {}, {{0, 0, 1, 0.5, true}})));
    EXPECT_NE(genome_hash(base), genome_hash(w));
    EXPECT_NE(genome_hash(base), genome_hash(e));
    EXPECT_NE(genome_hash(base), genome_hash(a));
}

TEST(Random, SameSeedSameStreamAndUniformInRange) {
    Rng a(42), b(42), c(43);
    bool differs = false;
    for (int i = 0; i < 1000; ++i) {
        const double x = a.uniform();
        EXPECT_EQ(x, b.uniform());
        differs |= x != c.uniform();
        EXPECT_GE(x, 0.0);
        EXPECT_LT(x, 1.0);
    }
    EXPECT_TRUE(differs);
    Rng r(5);
    double sum = 0, sq = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const double z = r.normal();
        sum += z, sq += z * z;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.02);
    EXPECT_NEAR(sq / n, 1.0, 0.03);
}

TEST(Activation, NamesRoundTrip) {
    for (int i = 0; i < kActivationCount; ++i) {
        const auto a = static_cast<Activation>(i);
        EXPECT_EQ(activation_from_name(activation_name(a)), a);
    }
    EXPECT_FALSE(activation_from_name("no_such_function").has_value());
}
