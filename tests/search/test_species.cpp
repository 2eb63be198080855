#include <gtest/gtest.h>

#include "search/species.h"
#include "tests/neat/genome_builder.h"

using namespace neatfx;
using namespace neatfx::neat;
using namespace neatfx::search;
using neat::testing::make_genome;

TEST(Compatibility, IdenticalGenomesAreAtDistanceZero) {
    const Genome a = make_genome(2, {2}, {}, {{0, 0, 2, 0.3, true}, {1, 1, 2, -0.7, true}});
    EXPECT_EQ(compatibility_distance(a, a, {}), 0.0);
}

TEST(Compatibility, CountsExcessDisjointAndMeanWeightDifference) {
    // a: 0,1,2   b: 0,1,3,4 -> matching 0,1 (|dw| 0.5 and 0), disjoint 2, excess 3 and 4.
    const Genome a = make_genome(3, {3}, {5},
                                 {{0, 0, 3, 1.0, true}, {1, 1, 3, 1.0, true}, {2, 2, 3, 1.0, true}});
    const Genome b = make_genome(3, {3}, {5},
                                 {{0, 0, 3, 1.5, true}, {1, 1, 3, 1.0, true}, {3, 0, 5, 1.0, true},
                                  {4, 5, 3, 1.0, true}});
    CompatibilitySettings s;  // c1 = c2 = 1, c3 = 0.4, N = 1 for small genomes
    EXPECT_DOUBLE_EQ(compatibility_distance(a, b, s), 2.0 + 1.0 + 0.4 * 0.25);
    EXPECT_DOUBLE_EQ(compatibility_distance(b, a, s), compatibility_distance(a, b, s));
    s.small_genome = 0;  // normalise by the larger genome's 4 genes
    EXPECT_DOUBLE_EQ(compatibility_distance(a, b, s), 2.0 / 4 + 1.0 / 4 + 0.4 * 0.25);
    s.c1 = 2.0, s.c2 = 0.0, s.c3 = 0.0, s.small_genome = 20;
    EXPECT_DOUBLE_EQ(compatibility_distance(a, b, s), 4.0);
}

TEST(Compatibility, ActivationTermSeparatesDifferentFunctions) {
    Genome a = make_genome(1, {1}, {}, {{0, 0, 1, 1.0, true}});
    Genome b = a;
    b.hidden_activation = Activation::Sine;
    CompatibilitySettings s;
    EXPECT_EQ(compatibility_distance(a, b, s), 0.0);
    s.activation_term = 1.5;
    EXPECT_EQ(compatibility_distance(a, b, s), 1.5);
}

TEST(Speciation, SplitsAPopulationIntoItsStructuralClusters) {
    // Three clusters: minimal (genes 0,1), with extra genes 10-13, with extra genes 20-23.
    std::vector<Genome> genomes;
    for (int i = 0; i < 4; ++i) {
        const double w = 0.1 * i;
        genomes.push_back(make_genome(2, {2}, {}, {{0, 0, 2, w, true}, {1, 1, 2, w, true}}));
        genomes.push_back(make_genome(2, {2}, {7, 8},
                                      {{0, 0, 2, w, true}, {1, 1, 2, w, true}, {10, 0, 7, w, true},
                                       {11, 7, 2, w, true}, {12, 1, 8, w, true}, {13, 8, 2, w, true}}));
        genomes.push_back(make_genome(2, {2}, {9, 10},
                                      {{0, 0, 2, w, true}, {1, 1, 2, w, true}, {20, 0, 9, w, true},
                                       {21, 9, 2, w, true}, {22, 1, 10, w, true}, {23, 10, 2, w, true}}));
    }
    SpeciationState state;
    state.threshold = 3.0;
    Rng rng(1);
    speciate(genomes, state, {}, 0, rng);
    ASSERT_EQ(state.species.size(), 3u);
    for (size_t s = 0; s < 3; ++s) {
        ASSERT_EQ(state.species[s].members.size(), 4u);
        for (int m : state.species[s].members) EXPECT_EQ(m % 3, static_cast<int>(s));
    }
    // Same genomes again: they stay in their species (representatives carry over).
    speciate(genomes, state, {}, 1, rng);
    EXPECT_EQ(state.species.size(), 3u);
    EXPECT_EQ(state.next_species_id, 3u);
}

TEST(Speciation, DynamicThresholdMovesTowardsTheTargetAndStaysPositive) {
    SpeciationState state;
    state.threshold = 1.0;
    state.species.resize(2);
    adjust_threshold(state, 5, 0.4, 0.3);
    EXPECT_DOUBLE_EQ(state.threshold, 0.6);
    adjust_threshold(state, 5, 0.4, 0.3);
    EXPECT_DOUBLE_EQ(state.threshold, 0.3);
    state.species.resize(9);
    adjust_threshold(state, 5, 0.4, 0.3);
    EXPECT_DOUBLE_EQ(state.threshold, 0.7);
}
