// The search toward a target (search/target_search.h): a NEAT phase over whole effects, then a
// (1+lambda)-ES on the best few. Every batch is bred on the caller's thread from one seeded
// generator and evaluated on the pool, each result in its own slot, so the outcome of an
// evaluation budget does not depend on the thread count.
#include "search/target_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "evo/breed.h"
#include "evo/descriptor.h"
#include "evo/genes.h"
#include "evo/reset.h"
#include "evo/variation.h"
#include "search/population.h"

namespace neatfx::search {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Candidates kept for the spread of the nine and the refinement's parents.
constexpr size_t kArchive = 256;
/// The ES's first weight step (std-dev) and its bounds; a settings-gene child mutates the genes
/// at strength sigma / kSigma0 (1: the designer's gene step).
constexpr double kSigma0 = 0.2, kSigmaMin = 0.01, kSigmaMax = 1.0;

struct Scored {
    evo::EffectAsset asset;
    evo::Descriptor descriptor;
    double distance = kInf;
    uint64_t order = 0;  ///< evaluation number: ties go to the earlier
};

bool closer(const Scored& a, const Scored& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.order < b.order;
}

/// NEAT's settings for effects: a small population steered to about eight species, genomes
/// told apart by their hidden activation too; the 2002 paper's selection otherwise.
NeatSettings effect_neat_settings(int population) {
    NeatSettings s;
    s.population_size = population;
    s.compatibility.activation_term = 1.0;
    s.dynamic_threshold = true;
    s.target_species = std::max(2, population / 8);
    s.elitism_min_species_size = 2;
    return s;
}

/// NEAT's fitness (>= 0, larger is better) of a distance: 1 at the target, 1/2 at its noise floor.
double fitness_of(double distance, double floor) {
    return std::isfinite(distance) ? 1.0 / (1.0 + distance / floor) : 0.0;
}

/// Evaluates batches on the pool within the budget, and keeps the closest seen.
class Evaluator {
public:
    /// Toward `target`'s behaviour, or by `fitness` when it is given.
    Evaluator(const evo::EffectAsset& target, const TargetDistance* fitness, const SearchOptions& o,
              net::ThreadPool& pool, const std::atomic<bool>* cancel)
        : o_(o), pool_(pool), cancel_(cancel), t0_(Clock::now()), fitness_(fitness),
          want_(fitness ? evo::Descriptor{} : evo::describe(target.effect)) {}

    /// Evaluates `batch` (all of it, or what the budget has left) and returns the distances in
    /// batch order; kInf where not evaluated. The evaluated enter the archive.
    std::vector<double> run(const std::vector<evo::EffectAsset>& batch) {
        const size_t n = o_.evaluations > 0 ? std::min(batch.size(), o_.evaluations - std::min(done_, o_.evaluations))
                                            : batch.size();
        std::vector<double> distance(batch.size(), kInf);
        std::vector<evo::Descriptor> d(n);
        std::vector<char> evaluated(n, 0);
        const auto deadline = t0_ + std::chrono::duration<double>(o_.seconds);
        pool_.run(n, [&](size_t i, size_t) {
            if (cancelled() || (o_.seconds > 0.0 && Clock::now() >= deadline)) return;
            d[i] = evo::describe(batch[i].effect);
            const double v = fitness_ ? fitness_->distance(batch[i].effect) : evo::descriptor_distance(d[i], want_);
            distance[i] = std::isfinite(v) && d[i].finite ? v : kInf;
            evaluated[i] = 1;
        });
        for (size_t i = 0; i < n; ++i) {
            if (!evaluated[i]) continue;
            ++done_;
            if (std::isfinite(distance[i])) archive_.push_back({batch[i], d[i], distance[i], done_});
        }
        std::sort(archive_.begin(), archive_.end(), closer);
        if (archive_.size() > kArchive) archive_.resize(kArchive);
        return distance;
    }

    bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
    double seconds() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
    /// The share of the budget used, 0..1 (the larger of evaluations and time).
    double used() const {
        double u = 0.0;
        if (o_.evaluations > 0) u = static_cast<double>(done_) / static_cast<double>(o_.evaluations);
        if (o_.seconds > 0.0) u = std::max(u, seconds() / o_.seconds);
        return u;
    }
    bool over() const { return cancelled() || used() >= 1.0; }
    size_t done() const { return done_; }
    const std::vector<Scored>& archive() const { return archive_; }
    double best() const { return archive_.empty() ? kInf : archive_.front().distance; }

private:
    const SearchOptions& o_;
    net::ThreadPool& pool_;
    const std::atomic<bool>* cancel_;
    Clock::time_point t0_;
    const TargetDistance* fitness_;
    evo::Descriptor want_;
    size_t done_ = 0;
    std::vector<Scored> archive_;  ///< the closest, closest first
};

/// Up to `n` of the archive, closest first, none within `floor` of an earlier pick; fewer than
/// `n` apart are filled up with the closest others.
std::vector<const Scored*> spread(const std::vector<Scored>& archive, size_t n, double floor) {
    std::vector<const Scored*> picks;
    for (const Scored& s : archive) {
        if (picks.size() == n) break;
        bool apart = true;
        for (const Scored* p : picks) apart = apart && evo::descriptor_distance(s.descriptor, p->descriptor) > floor;
        if (apart) picks.push_back(&s);
    }
    for (const Scored& s : archive) {
        if (picks.size() == n) break;
        if (std::find(picks.begin(), picks.end(), &s) == picks.end()) picks.push_back(&s);
    }
    std::sort(picks.begin(), picks.end(), [](const Scored* a, const Scored* b) { return closer(*a, *b); });
    return picks;
}

/// The NEAT phase: a reset's random candidates of the target's class (its designer-fixed
/// settings), bred generation by generation with the designer's operators (evo::mutate,
/// evo::cross) on NEAT's choices, until `until` of the budget is used.
void neat_phase(const evo::EffectAsset& target, const SearchOptions& o, double floor, double until,
                Evaluator& eval, Rng& rng, SearchResult& out, const SearchProgress& progress) {
    const fx::EffectClass cls = target.effect->cls;
    Selection selection(effect_neat_settings(o.population));
    std::vector<evo::EffectAsset> pop =
        evo::reset_candidates(cls, target.effect->settings, {}, static_cast<size_t>(o.population), rng, false, o.pins);
    evo::BreedSettings breed;
    breed.pins = o.pins;
    const double half_spread = 0.5 * std::log(o.strength_spread);
    for (bool first = true;; first = false) {
        const std::vector<double> distance = eval.run(pop);
        if (first) {
            const auto nine = distance.begin() + static_cast<std::ptrdiff_t>(std::min(kResults, distance.size()));
            out.start = *std::min_element(distance.begin(), nine);
        }
        if (progress) progress(eval.done(), eval.best());
        if (eval.over() || eval.used() >= until) return;
        std::vector<double> fitness(distance.size());
        std::vector<neat::Genome> genomes;
        for (size_t i = 0; i < pop.size(); ++i) {
            fitness[i] = fitness_of(distance[i], floor);
            genomes.push_back(pop[i].effect->genome);
        }
        std::vector<evo::EffectAsset> next;
        for (const Birth& b : selection.next_generation(genomes, fitness, rng)) {
            const auto mom = static_cast<size_t>(b.mom);
            breed.strength = std::exp(rng.uniform(-half_spread, half_spread));
            if (b.dad < 0) {
                next.push_back(b.mutate ? evo::mutate(pop[mom], breed, rng.next()) : pop[mom]);
                continue;
            }
            const auto dad = static_cast<size_t>(b.dad);
            const bool mom_fitter = fitness[mom] >= fitness[dad];
            evo::EffectAsset child = evo::cross(pop[mom_fitter ? mom : dad], pop[mom_fitter ? dad : mom], rng.next());
            next.push_back(b.mutate ? evo::mutate(child, breed, rng.next()) : std::move(child));
        }
        pop = std::move(next);
    }
}

/// One ES child of `parent`: its weights moved by a gaussian of `sigma`, or (every other child)
/// its settings genes mutated at strength sigma / kSigma0.
evo::EffectAsset es_child(const evo::EffectAsset& parent, double sigma, bool genes, const evo::Pins& pins, Rng& rng) {
    if (genes) {
        fx::EffectSettings s = parent.effect->settings;
        bool changed = false;
        for (int attempt = 0; attempt < 8 && !changed; ++attempt)
            changed = evo::mutate_genes(s, parent.effect->cls, sigma / kSigma0, false, rng);
        evo::apply_pins(s, pins);  // a pinned row stays the designer's
        std::string err;
        if (changed)
            if (auto e = evo::with_settings(parent.effect, s, evo::SettingsPart::Genes, rng, &err)) {
                evo::EffectAsset child{std::move(*e), parent.metadata, {}};
                child.lineage = {evo::new_effect_id(rng), {parent.lineage.id}, parent.lineage.generation + 1};
                return child;
            }
    }
    evo::BreedSettings b;
    b.pins = pins;
    b.refine = true;
    b.refine_power = sigma;
    return evo::mutate(parent, b, rng.next());
}

/// The refinement: a (1+lambda)-ES per parent, the step widened after a success and narrowed
/// after a failure (Rechenberg's rule), until the budget is used.
void refine_phase(const SearchOptions& o, double floor, Evaluator& eval, Rng& rng, const SearchProgress& progress) {
    struct Line {
        Scored parent;
        double sigma = kSigma0;
    };
    std::vector<Line> lines;
    for (const Scored* s : spread(eval.archive(), static_cast<size_t>(o.refine_parents), floor)) lines.push_back({*s});
    const auto lambda = static_cast<size_t>(o.refine_children);
    while (!lines.empty() && !eval.over()) {
        std::vector<evo::EffectAsset> batch;
        for (const Line& l : lines)
            for (size_t j = 0; j < lambda; ++j) batch.push_back(es_child(l.parent.asset, l.sigma, j % 2 == 1, o.pins, rng));
        const std::vector<double> distance = eval.run(batch);
        for (size_t k = 0; k < lines.size(); ++k) {
            Line& l = lines[k];
            size_t best = k * lambda;
            for (size_t j = k * lambda; j < (k + 1) * lambda; ++j)
                if (distance[j] < distance[best]) best = j;
            if (distance[best] < l.parent.distance) {
                l.parent.asset = batch[best];
                l.parent.distance = distance[best];
                l.sigma = std::min(kSigmaMax, l.sigma * 1.5);
            } else {
                l.sigma = std::max(kSigmaMin, l.sigma * 0.7);
            }
        }
        if (progress) progress(eval.done(), eval.best());
    }
}

/// `v` as printf's %g writes it ("-1", "0.01", "1e+09").
std::string shortest(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace

std::string validate_search(const SearchOptions& o) {
    if (o.evaluations == 0 && o.seconds == 0.0) return "budget: give a number of evaluations or of seconds";
    if (o.evaluations != 0 && (o.evaluations < kResults || o.evaluations > kMaxEvaluations))
        return "evaluations: must be " + std::to_string(kResults) + ".." + std::to_string(kMaxEvaluations) +
               ", got " + std::to_string(o.evaluations);
    if (o.seconds != 0.0 && !(o.seconds >= kMinSeconds && o.seconds <= kMaxSeconds))
        return "seconds: must be in [0.1, 3600], got " + shortest(o.seconds);
    if (o.population < 2 || o.population > 10000) return "population: must be 2..10000";
    if (!(o.strength_spread >= 1.0 && o.strength_spread <= 100.0)) return "strength_spread: must be in [1, 100]";
    if (!(o.refine_share >= 0.0 && o.refine_share <= 1.0)) return "refine_share: must be in [0, 1]";
    if (o.refine_parents < 1 || o.refine_parents > 100) return "refine_parents: must be 1..100";
    if (o.refine_children < 1 || o.refine_children > 1000) return "refine_children: must be 1..1000";
    return "";
}

double closed_share(double start, double best, double floor) {
    const double span = start - floor;
    return span > 0.0 ? (start - best) / span : 0.0;
}

namespace {

/// Both searches: toward `target`'s behaviour, or by `fitness` when it is given.
SearchResult run_search(const evo::EffectAsset& target, const TargetDistance* fitness, const SearchOptions& o,
                        net::ThreadPool* pool, const SearchProgress& progress, const std::atomic<bool>* cancel) {
    if (std::string err = validate_search(o); !err.empty()) throw evo::BreedError("search: " + err);
    std::optional<net::ThreadPool> own;
    if (!pool) pool = &own.emplace(1);
    SearchResult out;
    const double behaviour_floor = std::max(evo::noise_floor(target.effect), 1e-3);
    out.floor = fitness ? std::max(fitness->floor, 1e-3) : behaviour_floor;
    Evaluator eval(target, fitness, o, *pool, cancel);
    Rng rng(o.seed);
    neat_phase(target, o, out.floor, 1.0 - o.refine_share, eval, rng, out, progress);
    refine_phase(o, behaviour_floor, eval, rng, progress);
    for (const Scored* s : spread(eval.archive(), kResults, behaviour_floor)) out.candidates.push_back({s->asset, s->distance});
    out.best = eval.best();
    if (!std::isfinite(out.start)) out.start = out.best;
    out.evaluations = eval.done();
    out.seconds = eval.seconds();
    out.cancelled = eval.cancelled();
    return out;
}

}  // namespace

SearchResult search_toward(const evo::EffectAsset& target, const SearchOptions& o, net::ThreadPool* pool,
                           const SearchProgress& progress, const std::atomic<bool>* cancel) {
    return run_search(target, nullptr, o, pool, progress, cancel);
}

SearchResult search_toward(const evo::EffectAsset& like, const TargetDistance& fitness, const SearchOptions& o,
                           net::ThreadPool* pool, const SearchProgress& progress, const std::atomic<bool>* cancel) {
    return run_search(like, &fitness, o, pool, progress, cancel);
}

}  // namespace neatfx::search
