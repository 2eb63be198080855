#include <gtest/gtest.h>

#include <set>

#include "neat/crossover.h"
#include "tests/neat/genome_builder.h"

using namespace neatfx;
using namespace neatfx::neat;
using neat::testing::make_genome;

namespace {

// The two parents of the 2002 paper's Fig. 4 (inputs 1-3, output 4, hidden 5 and 6). Weights
// are +innovation in parent 1 and -innovation in parent 2, so a child's weight tells its source.
Genome parent1() {
    return make_genome(4, {4}, {5},
                       {{1, 1, 4, 1, true}, {2, 2, 4, 2, false}, {3, 3, 4, 3, true},
                        {4, 2, 5, 4, true}, {5, 5, 4, 5, true}, {8, 1, 5, 8, true}});
}
Genome parent2() {
    return make_genome(4, {4}, {5, 6},
                       {{1, 1, 4, -1, true}, {2, 2, 4, -2, false}, {3, 3, 4, -3, true},
                        {4, 2, 5, -4, true}, {5, 5, 4, -5, false}, {6, 5, 6, -6, true},
                        {7, 6, 4, -7, true}, {9, 3, 5, -9, true}, {10, 1, 6, -10, true}});
}

std::set<Innovation> innovations(const Genome& g) {
    std::set<Innovation> s;
    for (const auto& c : g.connections) s.insert(c.innovation);
    return s;
}

}  // namespace

TEST(Crossover, DisjointAndExcessComeFromTheFitterParent) {
    Rng rng(1);
    const CrossoverSettings s;
    const Genome a = crossover(parent1(), 2.0, parent2(), 1.0, s, rng);
    EXPECT_EQ(innovations(a), (std::set<Innovation>{1, 2, 3, 4, 5, 8}));
    const Genome b = crossover(parent1(), 1.0, parent2(), 2.0, s, rng);
    EXPECT_EQ(innovations(b), (std::set<Innovation>{1, 2, 3, 4, 5, 6, 7, 9, 10}));
    EXPECT_EQ(b.num_hidden(), 2);
    EXPECT_EQ(check_genome(a, true), "");
    EXPECT_EQ(check_genome(b, true), "");
}

TEST(Crossover, EqualFitnessInheritsDisjointAndExcessFromBoth) {
    Rng rng(2);
    const Genome c = crossover(parent1(), 1.0, parent2(), 1.0, {}, rng);
    EXPECT_EQ(innovations(c), (std::set<Innovation>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
    EXPECT_EQ(check_genome(c, true), "");
}

TEST(Crossover, MatchingGenesComeFromEitherParentAtRandom) {
    Rng rng(3);
    int from_first = 0, total = 0;
    for (int i = 0; i < 4000; ++i) {
        const Genome c = crossover(parent1(), 2.0, parent2(), 1.0, {}, rng);
        for (const auto& g : c.connections) {
            if (g.innovation > 5) {
                EXPECT_GT(g.weight, 0.0) << "a disjoint gene must come from the fitter parent";
                continue;
            }
            from_first += g.weight > 0;
            ++total;
        }
    }
    EXPECT_NEAR(static_cast<double>(from_first) / total, 0.5, 0.02);
}

TEST(Crossover, GeneDisabledInEitherParentStaysDisabledThreeTimesInFour) {
    Rng rng(4);
    const int n = 40000;
    int both_disabled = 0, one_disabled = 0, enabled_both = 0;
    for (int i = 0; i < n; ++i) {
        const Genome c = crossover(parent1(), 1.0, parent2(), 1.0, {}, rng);
        both_disabled += !c.connections[c.connection_index(2)].enabled;  // disabled in both
        one_disabled += !c.connections[c.connection_index(5)].enabled;   // disabled in parent 2 only
        enabled_both += !c.connections[c.connection_index(1)].enabled;   // enabled in both
    }
    // 0.75, not 0.875 (the double application neat-python once had); sigma ~ 0.0022.
    EXPECT_NEAR(static_cast<double>(both_disabled) / n, 0.75, 0.01);
    EXPECT_NEAR(static_cast<double>(one_disabled) / n, 0.75, 0.01);
    EXPECT_EQ(enabled_both, 0);
}

TEST(Crossover, UnionNeverClosesACycleInFeedForwardMode) {
    // a: 5 -> 6, b: 6 -> 5. Each is acyclic; together they would be a cycle.
    const Genome a = make_genome(1, {1}, {5, 6}, {{0, 0, 5, 1, true}, {1, 5, 6, 1, true}, {2, 6, 1, 1, true}});
    const Genome b = make_genome(1, {1}, {5, 6}, {{0, 0, 5, 1, true}, {3, 6, 5, 1, true}, {2, 6, 1, 1, true}});
    Rng rng(5);
    for (int i = 0; i < 50; ++i) {
        const Genome c = crossover(a, 1.0, b, 1.0, {}, rng);
        EXPECT_FALSE(has_cycle(c));
        EXPECT_EQ(check_genome(c, true), "");
    }
}

TEST(Crossover, ManyParentsCanAllContributeGenes) {
    const Genome a = make_genome(3, {3}, {}, {{0, 0, 3, 1, true}});
    const Genome b = make_genome(3, {3}, {}, {{1, 1, 3, 1, true}});
    const Genome c = make_genome(3, {3}, {}, {{2, 2, 3, 1, true}});
    const Genome* parents[] = {&a, &b, &c};
    Rng rng(6);
    const Genome child = crossover_many(parents, {}, rng);
    EXPECT_EQ(innovations(child), (std::set<Innovation>{0, 1, 2}));
}
