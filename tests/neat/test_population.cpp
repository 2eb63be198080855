#include <gtest/gtest.h>

#include "tests/neat/genome_builder.h"

#include <numeric>

#include "experiments/xor.h"
#include "neat/population.h"

using namespace neatfx;
using namespace neatfx::neat;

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
    const auto q = Population::offspring_quotas({1.0, 2.0, 1.0}, {true, true, true}, 9);
    EXPECT_EQ(std::accumulate(q.begin(), q.end(), 0), 9);
    EXPECT_GT(q[1], q[0]);
    const auto zero = Population::offspring_quotas({0.0, 0.0, 0.0}, {true, true, true}, 9);
    EXPECT_EQ(zero, (std::vector<int>{3, 3, 3}));
    const auto blocked = Population::offspring_quotas({5.0, 1.0, 1.0}, {false, true, true}, 7);
    EXPECT_EQ(blocked[0], 0);
    EXPECT_EQ(blocked[1] + blocked[2], 7);
    const auto tiny = Population::offspring_quotas({1.0, 1.0, 1.0, 1.0}, {true, true, true, true}, 1);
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
