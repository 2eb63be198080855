// The search toward a known target effect: population-based NEAT over whole effects (genome and
// settings genes, speciated, fitness from the behaviour distance to the target), then a
// (1+lambda)-ES with step-size adaptation on the best few, all evaluations on the thread pool.
// The target is an effect, or any distance (a reference clip). Deterministic for a seed and an
// evaluation budget (docs/architecture.md, "The search").
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evo/asset.h"
#include "evo/pins.h"
#include "net/thread_pool.h"

namespace neatfx::search {

inline constexpr size_t kMaxEvaluations = 10'000'000;  ///< the largest evaluation budget
inline constexpr double kMinSeconds = 0.1;             ///< the smallest time budget
inline constexpr double kMaxSeconds = 3600.0;          ///< the largest time budget
inline constexpr size_t kResults = 9;                  ///< candidates a search hands back

struct SearchOptions {
    uint64_t seed = 1;
    /// Stop after this many candidate evaluations (0: no such limit). With it alone, the result
    /// depends on nothing but the seed and the target, whatever the threads or the clock.
    size_t evaluations = 0;
    double seconds = 0.0;      ///< stop after this long, wall clock (0: no such limit)
    int population = 32;       ///< NEAT's population, kept constant
    /// NEAT's mutants are bred at strengths log-uniform in [1/sqrt(spread), sqrt(spread)] times
    /// the designer's step (1: always the designer's step).
    double strength_spread = 1.0;
    double refine_share = 0.4; ///< of the budget, the last share goes to refinement
    int refine_parents = 3;    ///< the best few refined, each apart from the others
    int refine_children = 8;   ///< lambda, per parent and step
    evo::Pins pins;            ///< genes every candidate keeps (the designer's, evo/pins.h)
};

/// "" if `o` can run, else "FIELD: what is wrong" (a budget must be given and be in range).
std::string validate_search(const SearchOptions& o);

struct Candidate {
    evo::EffectAsset asset;
    double distance = 0.0;  ///< behaviour distance to the target (evo::descriptor_distance)
};

struct SearchResult {
    double floor = 0.0;  ///< the target's noise floor (evo::noise_floor)
    double start = 0.0;  ///< the closest of the first nine random candidates
    double best = 0.0;   ///< the closest found
    /// Up to kResults, closest first, no two within the floor of each other (when the search met
    /// fewer that far apart, the closest others fill up).
    std::vector<Candidate> candidates;
    size_t evaluations = 0;
    double seconds = 0.0;
    bool cancelled = false;
};

/// (start - best) / (start - floor): the share of the way to the noise floor closed; 0 when the
/// start is already at the floor.
double closed_share(double start, double best, double floor);

/// Called on the caller's thread between batches: evaluations so far, the best distance.
using SearchProgress = std::function<void(size_t evaluations, double best)>;

/// Searches effects of the target's class (with its designer-fixed settings) toward `target`'s
/// behaviour. `cancel`, checked before every evaluation, ends the search early with what it has
/// (`cancelled` set). Throws evo::BreedError for options validate_search refuses.
SearchResult search_toward(const evo::EffectAsset& target, const SearchOptions& options,
                           net::ThreadPool* pool = nullptr, const SearchProgress& progress = {},
                           const std::atomic<bool>* cancel = nullptr);

/// A target judged by something other than an effect's behaviour (a reference clip's look).
struct TargetDistance {
    /// A candidate's distance to the target; called on the pool's threads at once.
    std::function<double(const fx::CheckedEffect&)> distance;
    double floor = 0.0;  ///< the distance that counts as there (fitness is 1/2 at it), > 0
};

/// The same search with `fitness`'s distance: candidates of `like`'s class and designer-fixed
/// settings; the nine are spread by behaviour (evo::descriptor_distance) beyond `like`'s noise
/// floor. The result's distances and floor are `fitness`'s.
SearchResult search_toward(const evo::EffectAsset& like, const TargetDistance& fitness,
                           const SearchOptions& options, net::ThreadPool* pool = nullptr,
                           const SearchProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace neatfx::search
