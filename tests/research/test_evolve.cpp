// The evolvability benchmark's summary (research/evolve.h): the means over targets, the spread
// over seeds and the ratios to the oracle and to random, with only some strategies run.
#include <gtest/gtest.h>

#include <cmath>

#include "research/evolve.h"

namespace neatfx::research {
namespace {

constexpr size_t kOffspring = static_cast<size_t>(Strategy::Offspring);
constexpr size_t kRandom = static_cast<size_t>(Strategy::Random);

/// Two targets, one judge, offspring and random run: the closed shares of each run given.
EvolveFigures two_targets() {
    EvolveFigures f;
    f.judges = {"descriptor"};
    f.ran[kOffspring] = f.ran[kRandom] = true;
    const double offspring[2][2] = {{0.4, 0.6}, {0.8, 1.0}}, random[2][2] = {{0.1, 0.3}, {0.2, 0.2}};
    for (int t = 0; t < 2; ++t) {
        TargetFigures tf;
        tf.name = t == 0 ? "first" : "second";
        for (auto [s, runs] : {std::pair{kOffspring, offspring[t]}, std::pair{kRandom, random[t]}}) {
            tf.closed20_runs[s] = {{runs[0], runs[1]}};
            tf.closed20[s] = {(runs[0] + runs[1]) / 2};
            tf.closed10[s] = {tf.closed20[s][0] / 2};
            tf.gap20[s] = {1.0 - tf.closed20[s][0]};
        }
        f.targets.push_back(tf);
    }
    return f;
}

TEST(EvolveSummary, MeansOverTargetsAndLeavesStrategiesNotRunEmpty) {
    const EvolveSummary s = summarise(two_targets());
    ASSERT_EQ(s.closed20[kOffspring].size(), 1u);
    EXPECT_DOUBLE_EQ(s.closed20[kOffspring][0], (0.5 + 0.9) / 2);
    EXPECT_DOUBLE_EQ(s.closed10[kOffspring][0], (0.25 + 0.45) / 2);
    EXPECT_DOUBLE_EQ(s.gap20[kRandom][0], (0.8 + 0.8) / 2);
    for (size_t k = 0; k < kStrategyCount; ++k) {
        if (k == kOffspring || k == kRandom) continue;
        EXPECT_TRUE(s.closed20[k].empty() && s.gap20[k].empty() && s.share_of_oracle[k].empty()) << k;
    }
}

TEST(EvolveSummary, SpreadIsOverSeedsOfTheTargetMean) {
    const EvolveSummary s = summarise(two_targets());
    // Offspring's runs, each averaged over the targets: 0.6 and 0.8, a sample deviation of sqrt(0.02).
    EXPECT_NEAR(s.spread20[kOffspring][0], std::sqrt(0.02), 1e-12);
    EXPECT_NEAR(s.spread20[kRandom][0], std::sqrt(0.005), 1e-12);  // 0.15 and 0.25
}

TEST(EvolveSummary, RatiosNeedTheirReferenceRun) {
    const EvolveSummary s = summarise(two_targets());
    EXPECT_TRUE(std::isnan(s.share_of_oracle[kOffspring][0]));  // the oracle was not run
    EXPECT_DOUBLE_EQ(s.gap_over_random[kOffspring][0], (1.0 - 0.7) / 0.8);
    EXPECT_DOUBLE_EQ(s.gap_over_random[kRandom][0], 1.0);
}

}  // namespace
}  // namespace neatfx::research
