#include <gtest/gtest.h>

#include "tests/neat/genome_builder.h"

#include <numeric>

#include "search/population.h"
#include "research/xor.h"

using namespace neatfx;
using namespace neatfx::neat;
using namespace neatfx::search;

namespace {

NeatSettings settings_of_size(int n) {
    NeatSettings s;
    s.population_size = n;
    s.mutation.add_node_prob = 0.1;
    s.mutation.add_connection_prob = 0.2;
    return s;
}

// Any fitness: deterministic noise from the genome's hash.
double noisy_fitness(const Genome& g) { return static_cast<double>(genome_hash(g) % 1000) / 100.0; }

}  // namespace

TEST(Population, SizeStaysExactlyConstantOverAHundredGenerations) {
    for (int size : {150, 9, 2, 1}) {
        Population pop(settings_of_size(size), neat::testing::test_layout(5, 6, true), Activation::Tanh, Activation::Tanh, 7);
        for (int gen = 0; gen < 100; ++gen) {
            pop.evaluate(noisy_fitness);
            pop.next_generation();
            ASSERT_EQ(static_cast<int>(pop.genomes.size()), size) << "generation " << gen;
        }
        for (const auto& g : pop.genomes) EXPECT_EQ(check_genome(g, true), "");
    }
}

TEST(Population, AllZeroFitnessAndTotalStagnationStillBreed) {
    auto s = settings_of_size(9);
    s.stagnation_generations = 1;  // every species stagnates at once
    Population pop(s, neat::testing::test_layout(2, 1, true), Activation::Tanh, Activation::Tanh, 3);
    for (int gen = 0; gen < 50; ++gen) {
        pop.evaluate([](const Genome&) { return 0.0; });
        pop.next_generation();
        ASSERT_EQ(pop.genomes.size(), 9u);
    }
    for (int gen = 0; gen < 50; ++gen) {
        pop.evaluate([](const Genome&) { return std::nan(""); });  // garbage in: treated as 0
        pop.next_generation();
        ASSERT_EQ(pop.genomes.size(), 9u);
    }
}

TEST(Population, OffspringQuotasAddUpAndFollowSharedFitness) {
    const auto q = Selection::offspring_quotas({1.0, 2.0, 1.0}, {true, true, true}, 9);
    EXPECT_EQ(std::accumulate(q.begin(), q.end(), 0), 9);
    EXPECT_GT(q[1], q[0]);
    const auto zero = Selection::offspring_quotas({0.0, 0.0, 0.0}, {true, true, true}, 9);
    EXPECT_EQ(zero, (std::vector<int>{3, 3, 3}));
    const auto blocked = Selection::offspring_quotas({5.0, 1.0, 1.0}, {false, true, true}, 7);
    EXPECT_EQ(blocked[0], 0);
    EXPECT_EQ(blocked[1] + blocked[2], 7);
    const auto tiny = Selection::offspring_quotas({1.0, 1.0, 1.0, 1.0}, {true, true, true, true}, 1);
    EXPECT_EQ(std::accumulate(tiny.begin(), tiny.end(), 0), 1);
}

TEST(Population, TheBestSpeciesIsNeverDroppedForStagnation) {
    auto s = settings_of_size(30);
    s.stagnation_generations = 2;
    s.elitism_min_species_size = 0;  // every species keeps its champion
    s.mutation.add_node_prob = 0.0;
    s.mutation.add_connection_prob = 0.0;
    s.mutation.weight_mutate_prob = 0.0;  // offspring of the champion stay identical
    s.crossover.disable_prob = 0.0;
    Population pop(s, neat::testing::test_layout(2, 1, true), Activation::Tanh, Activation::Tanh, 5);
    const Genome champion = pop.genomes[0];
    const uint64_t champion_hash = genome_hash(champion);
    auto fitness = [&](const Genome& g) { return genome_hash(g) == champion_hash ? 10.0 : 1.0; };
    for (int gen = 0; gen < 20; ++gen) {
        pop.evaluate(fitness);
        pop.next_generation();
        bool found = false;
        for (const auto& g : pop.genomes) found |= genome_hash(g) == champion_hash;
        ASSERT_TRUE(found) << "the best genome was lost at generation " << gen;
    }
}

TEST(Population, SameSeedGivesTheSameBestGenomeBitForBit) {
    auto run = [](uint64_t seed) {
        Population pop(experiments::xor_settings(), neat::testing::test_layout(2, 1, true), Activation::Sigmoid,
                       Activation::Sigmoid, seed);
        for (int gen = 0; gen < 25; ++gen) {
            pop.evaluate(experiments::xor_fitness);
            pop.next_generation();
        }
        pop.evaluate(experiments::xor_fitness);
        return genome_hash(pop.genomes[pop.best_index()]);
    };
    EXPECT_EQ(run(11), run(11));
    EXPECT_NE(run(11), run(12));
}
