// The evolvability benchmark (`neatfx bench evolve`): a simulated designer works toward frozen
// targets (research/targets.h) by always picking the candidate of nine whose behaviour descriptor
// is closest, and judges say, independently, how much of the way it got. Never a timed test.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "evo/descriptor.h"
#include "research/targets.h"

namespace neatfx::research {

/// How each generation's nine are made.
enum class Strategy : uint8_t {
    Offspring,  ///< the editor's new generation (keep the parent, eight offspring)
    Mutation,   ///< plain mutation: the parent and eight evo::mutate children
    Random,     ///< nine new random candidates a generation (the best so far is kept)
    Oracle,     ///< the ceiling: the parent and the 8 of the editor's breeding pool closest to the target
    Listening,  ///< the editor with the designer model: one pick a generation
    Ranking,    ///< the editor with the model: the top 3 selected in order (bred from all three)
    Rejecting,  ///< as Ranking, and the 3 farthest rejected
};
inline constexpr int kStrategyCount = 7;
std::string_view strategy_name(Strategy s);

/// An independent measure of how close a candidate is to the target: `distance(candidate, seed)`
/// after `set_target(target)`; the seed is the candidate's simulation seed.
struct Judge {
    std::string name;
    std::function<void(const fx::CheckedEffect&)> set_target;
    std::function<double(const fx::CheckedEffect&, uint64_t seed)> distance;
};

/// The behaviour descriptor at the benchmark's own fixed resolution (more elements, other times
/// and seed than the selector's), the first judge.
Judge descriptor_judge();

struct EvolveOptions {
    int generations = 20;
    int seeds = 3;            ///< runs per target and strategy
    uint64_t seed = 1;
    double strength = 1.0;  ///< the designer's strength control for the Offspring strategy
    /// The strategies run (others are left out of the figures: run() false); all by default.
    std::array<bool, kStrategyCount> strategies{true, true, true, true, true, true, true};
    /// The editor's offspring of one parent (slot 0 is the parent itself, added by the caller):
    /// `count` children; the default is the editor's operator.
    std::function<std::vector<evo::EffectAsset>(const evo::EffectAsset& parent, size_t count, uint64_t seed)>
        offspring;
};

struct TargetFigures {
    std::string name;
    fx::EffectClass cls = fx::EffectClass::Generic;
    std::vector<double> floor;  ///< per judge: the target's distance to itself with other seeds
    /// [strategy][judge]: mean share of the way from the best of the first nine to the floor
    /// closed after 10 and after 20 generations, and the gap left above the floor after 20.
    std::array<std::vector<double>, kStrategyCount> closed10, closed20, gap20;
    /// [strategy][judge][run]: the share closed after 20 generations by each run (seed).
    std::array<std::vector<std::vector<double>>, kStrategyCount> closed20_runs;
};

struct EvolveFigures {
    std::vector<std::string> judges;
    std::array<bool, kStrategyCount> ran{};  ///< which strategies were run
    std::vector<TargetFigures> targets;
    std::array<double, kStrategyCount> duds{}, near_duplicates{};  ///< shares of the new candidates
    /// Per class, ms on this machine's cores: the Offspring strategy's eight for a fresh parent
    /// and for one 30 generations in, and the editor's reset.
    std::array<double, fx::kEffectClassCount> generation_ms_fresh{}, generation_ms_30{}, reset_ms{};
    /// Per class, ms: a new generation 30 generations into a session that listens (the designer
    /// model fitted to its history, a designer picking the closest to a fixed effect and rejecting
    /// the farthest), and whether the model was trusted there.
    std::array<double, fx::kEffectClassCount> listening_ms_30{};
    std::array<bool, fx::kEffectClassCount> listening_trusted{};
};

/// Runs the benchmark over `targets` with `judges` (the first is usually descriptor_judge()).
EvolveFigures measure_evolvability(const std::vector<Target>& targets, const std::vector<Judge>& judges,
                                   const EvolveOptions& options);

/// The figures over all targets, [strategy][judge]; a strategy not run has empty rows, and a ratio
/// whose reference strategy (the oracle, random) was not run is NaN.
struct EvolveSummary {
    std::array<std::vector<double>, kStrategyCount> closed10, closed20, gap20;
    std::array<std::vector<double>, kStrategyCount> spread20;         ///< std. dev. over seeds of closed20
    std::array<std::vector<double>, kStrategyCount> share_of_oracle;  ///< closed20 / the oracle's
    std::array<std::vector<double>, kStrategyCount> gap_over_random;  ///< gap20 / random's
};
EvolveSummary summarise(const EvolveFigures& figures);

/// A dud as the benchmark counts it: not finite, nothing alive at the later snapshot, frozen
/// (speed < 0.02 and extent < 0.05), or under 2% left of the earlier snapshot. It differs from
/// evo::dud_reason, by which the nine are picked, on purpose: it is the benchmark's check of those
/// picks, so it is a rule of its own (older than dud_reason) applied to the bench judge's
/// descriptors (descriptor_judge: other snapshot times, more elements), not the picking rule again
/// on the picking's descriptors, which would count no dud by construction. It has no darkness or
/// faintness test (those depend on the editor's view).
bool is_dud(const evo::Descriptor& d);

}  // namespace neatfx::research
