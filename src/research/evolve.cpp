// The evolvability benchmark (research/evolve.h).
#include "research/evolve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "evo/breed.h"
#include "evo/reset.h"
#include "evo/variation.h"
#include "net/thread_pool.h"

namespace neatfx::research {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// The pool the editor describes its breeding pools on (one thread per core).
net::ThreadPool& shared_pool() {
    static net::ThreadPool pool;
    return pool;
}

std::vector<evo::EffectAsset> editor_offspring(const evo::EffectAsset& parent, size_t count, uint64_t seed,
                                              double strength) {
    evo::BreedSettings b;
    b.strength = strength;
    return evo::editor_offspring(std::span<const evo::EffectAsset>(&parent, 1), count, b, seed, &shared_pool());
}

/// A designer who tells the session more than one pick: the shown nine ranked by distance (the
/// closest first), `picks` of them selected in that order and the `rejects` farthest rejected,
/// recorded in `history`; the next nine are the favourite and the editor's eight of the
/// selected, listening to the history, as iec::Session::new_generation makes them.
std::vector<evo::EffectAsset> listening_nine(const std::vector<evo::EffectAsset>& shown,
                                             const std::vector<double>& distance,
                                             std::vector<evo::Descriptor> described, size_t picks, size_t rejects,
                                             std::vector<evo::Gallery>& history, double strength, uint64_t seed) {
    std::vector<size_t> order(shown.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return distance[a] < distance[b]; });
    evo::Gallery g;
    g.shown = std::move(described);
    g.picked.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(std::min(picks, order.size())));
    for (size_t k = 0; k < rejects && k + g.picked.size() < order.size(); ++k) g.rejected.push_back(order[order.size() - 1 - k]);
    history.push_back(std::move(g));
    if (history.size() > evo::kModelHistory) history.erase(history.begin());
    const evo::Listening listening = evo::listen_to(history);
    std::vector<evo::EffectAsset> parents;
    for (size_t p : history.back().picked) parents.push_back(shown[p]);
    evo::BreedSettings b;
    b.strength = strength;
    std::vector<evo::EffectAsset> nine = {parents[0]};
    for (auto& k : evo::editor_offspring(parents, 8, b, seed, &shared_pool(), &listening)) nine.push_back(std::move(k));
    return nine;
}

/// The editor's reset: the first nine of every run, and the Random strategy's nine.
std::vector<evo::EffectAsset> nine_random(fx::EffectClass cls, Rng& rng) {
    return evo::editor_reset(cls, fx::default_settings(cls), {}, 9, rng.next(), &shared_pool());
}

/// The oracle's eight: the parent's breeding pool as the editor draws it at `strength`, and of it
/// the eight closest to the selector's target.
std::vector<evo::EffectAsset> oracle_eight(const evo::EffectAsset& parent, const evo::Descriptor& target,
                                           double strength, uint64_t seed) {
    evo::BreedSettings b;  // as editor_offspring: the pool spreads the strength around the step
    const evo::VariationOptions vo;
    Rng rng(seed);
    std::vector<evo::PoolMember> pool =
        evo::breeding_pool(std::span<const evo::EffectAsset>(&parent, 1), vo.pool, b, strength, 0, rng);
    std::vector<double> dist(pool.size());
    shared_pool().run(pool.size(), [&](size_t i, size_t) {
        dist[i] = evo::descriptor_distance(evo::describe(pool[i].child.effect), target);
    });
    std::vector<size_t> order(pool.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return dist[x] < dist[y]; });
    std::vector<evo::EffectAsset> out;
    for (size_t i = 0; i < order.size() && out.size() < 8; ++i) out.push_back(std::move(pool[order[i]].child));
    return out;
}

/// The selector: the designer's eye, the descriptor at its default resolution.
struct Selector {
    evo::Descriptor target;
    double distance(const evo::EffectAsset& a, evo::Descriptor* out = nullptr) const {
        const evo::Descriptor d = evo::describe(a.effect);
        if (out) *out = d;
        return evo::descriptor_distance(d, target);
    }
};

struct Run {
    std::vector<double> judged0, judged10, judged20;  ///< per judge
    int made = 0, duds = 0, near = 0;
};

}  // namespace

std::string_view strategy_name(Strategy s) {
    switch (s) {
        case Strategy::Offspring: return "offspring";
        case Strategy::Mutation: return "mutation";
        case Strategy::Random: return "random";
        case Strategy::Oracle: return "oracle";
        case Strategy::Listening: return "listening";
        case Strategy::Ranking: return "ranking";
        case Strategy::Rejecting: return "rejecting";
    }
    return "offspring";
}

bool is_dud(const evo::Descriptor& d) {
    const evo::Snapshot& a = d.at.front();
    const evo::Snapshot& b = d.at.back();
    if (!d.finite) return true;
    if (b.alive <= 0.0f) return true;                         // nothing (left) to see
    if (b.speed < 0.02f && b.extent < 0.05f) return true;     // frozen in a point
    if (a.alive > 0.0f && b.alive < 0.02f * a.alive) return true;  // everything gone at once
    return false;
}

Judge descriptor_judge() {
    auto target = std::make_shared<evo::Descriptor>();
    auto options = [](uint64_t seed) {
        evo::DescriptorOptions o;
        o.max_elements = 720;
        o.times = {1.2, 2.6};
        o.seed = 1000 + seed;
        return o;
    };
    return {"descriptor",
            [target, options](const fx::CheckedEffect& e) { *target = evo::describe(e, options(0)); },
            [target, options](const fx::CheckedEffect& e, uint64_t seed) {
                return evo::descriptor_distance(evo::describe(e, options(seed)), *target);
            }};
}

EvolveFigures measure_evolvability(const std::vector<Target>& targets, const std::vector<Judge>& judges,
                                   const EvolveOptions& o) {
    EvolveFigures f;
    for (const Judge& j : judges) f.judges.push_back(j.name);
    f.ran = o.strategies;
    const auto offspring = o.offspring ? o.offspring
                                       : [&o](const evo::EffectAsset& p, size_t n, uint64_t seed) {
                                             return editor_offspring(p, n, seed, o.strength);
                                         };
    std::array<int, kStrategyCount> made{}, duds{}, near{};
    for (size_t ti = 0; ti < targets.size(); ++ti) {
        const Target& target = targets[ti];
        TargetFigures tf;
        tf.name = target.name;
        tf.cls = target.asset.effect->cls;
        Selector selector{evo::describe(target.asset.effect)};
        const double selector_floor = [&] {
            double s = 0;
            for (uint64_t seed = 2; seed <= 4; ++seed) {
                evo::DescriptorOptions d;
                d.seed = seed;
                s += evo::descriptor_distance(evo::describe(target.asset.effect, d), selector.target);
            }
            return s / 3;
        }();
        for (const Judge& j : judges) {
            j.set_target(target.asset.effect);
            double s = 0;
            for (uint64_t seed = 2; seed <= 4; ++seed) s += j.distance(target.asset.effect, seed);
            tf.floor.push_back(s / 3);
        }
        for (int si = 0; si < kStrategyCount; ++si) {
            const auto strategy = static_cast<Strategy>(si);
            if (!o.strategies[static_cast<size_t>(si)]) continue;
            std::vector<double> c10(judges.size()), c20(judges.size()), g20(judges.size());
            std::vector<std::vector<double>> runs(judges.size());
            for (int run = 0; run < o.seeds; ++run) {
                Rng rng(o.seed * 7919 + ti * 104729 + static_cast<uint64_t>(run) * 31);
                std::vector<evo::EffectAsset> nine = nine_random(tf.cls, rng);
                auto best_of = [&](const std::vector<evo::EffectAsset>& cands, const evo::EffectAsset* keep) {
                    const evo::EffectAsset* best = keep;
                    double best_d = keep ? selector.distance(*keep) : std::numeric_limits<double>::infinity();
                    for (const auto& c : cands) {
                        const double d = selector.distance(c);
                        if (d < best_d) best_d = d, best = &c;
                    }
                    return *best;
                };
                evo::EffectAsset pick = best_of(nine, nullptr);
                auto judge_all = [&](const evo::EffectAsset& a, std::vector<double>& out) {
                    out.clear();
                    for (const Judge& j : judges) {
                        j.set_target(target.asset.effect);
                        out.push_back(j.distance(a.effect, 1));
                    }
                };
                Run r;
                judge_all(pick, r.judged0);
                std::vector<evo::Gallery> history;  // the listening strategies' designer
                std::vector<evo::EffectAsset> shown = nine;
                for (int g = 1; g <= o.generations; ++g) {
                    std::vector<evo::EffectAsset> fresh;
                    evo::Descriptor parent_d;
                    selector.distance(pick, &parent_d);
                    if (strategy == Strategy::Listening || strategy == Strategy::Ranking || strategy == Strategy::Rejecting) {
                        std::vector<double> dist;
                        std::vector<evo::Descriptor> described(shown.size());
                        for (size_t i = 0; i < shown.size(); ++i) dist.push_back(selector.distance(shown[i], &described[i]));
                        const bool ranks = strategy != Strategy::Listening;
                        shown = listening_nine(shown, dist, std::move(described), ranks ? 3 : 1,
                                               strategy == Strategy::Rejecting ? 3 : 0, history, o.strength, rng.next());
                        fresh.assign(shown.begin() + 1, shown.end());
                    } else if (strategy == Strategy::Random) {
                        fresh = nine_random(tf.cls, rng);
                    } else if (strategy == Strategy::Offspring) {
                        fresh = offspring(pick, 8, rng.next());
                    } else if (strategy == Strategy::Oracle) {
                        fresh = oracle_eight(pick, selector.target, o.strength, rng.next());
                    } else {
                        for (int k = 0; k < 8; ++k) fresh.push_back(evo::mutate(pick, {}, rng.next()));
                    }
                    std::vector<evo::Descriptor> shown;
                    for (const auto& c : fresh) {
                        evo::Descriptor d = evo::describe(c.effect);
                        ++made[static_cast<size_t>(si)];
                        if (is_dud(d)) ++duds[static_cast<size_t>(si)];
                        // Near-duplicate: within half the target's noise floor of the parent or of
                        // another candidate shown (stricter than a filter would be).
                        bool dup = strategy != Strategy::Random && evo::descriptor_distance(d, parent_d) < 0.5 * selector_floor;
                        for (const auto& s : shown) dup = dup || evo::descriptor_distance(d, s) < 0.5 * selector_floor;
                        if (dup) ++near[static_cast<size_t>(si)];
                        shown.push_back(d);
                    }
                    pick = best_of(fresh, &pick);
                    if (g == 10) judge_all(pick, r.judged10);
                    if (g == o.generations) judge_all(pick, r.judged20);
                }
                if (r.judged10.empty()) r.judged10 = r.judged20;
                for (size_t j = 0; j < judges.size(); ++j) {
                    const double span = std::max(1e-9, r.judged0[j] - tf.floor[j]);
                    c10[j] += (r.judged0[j] - r.judged10[j]) / span / o.seeds;
                    c20[j] += (r.judged0[j] - r.judged20[j]) / span / o.seeds;
                    runs[j].push_back((r.judged0[j] - r.judged20[j]) / span);
                    g20[j] += std::max(0.0, r.judged20[j] - tf.floor[j]) / o.seeds;
                }
            }
            tf.closed10[static_cast<size_t>(si)] = c10;
            tf.closed20[static_cast<size_t>(si)] = c20;
            tf.gap20[static_cast<size_t>(si)] = g20;
            tf.closed20_runs[static_cast<size_t>(si)] = runs;
        }
        f.targets.push_back(std::move(tf));
    }
    for (int si = 0; si < kStrategyCount; ++si) {
        const double n = std::max(1, made[static_cast<size_t>(si)]);
        f.duds[static_cast<size_t>(si)] = duds[static_cast<size_t>(si)] / n;
        f.near_duplicates[static_cast<size_t>(si)] = near[static_cast<size_t>(si)] / n;
    }
    // Latency per class: a reset, a fresh parent's offspring, and one 30 generations into a
    // session of offspring.
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto cls = static_cast<fx::EffectClass>(c);
        Rng rng(o.seed + static_cast<uint64_t>(c));
        auto t0 = Clock::now();
        std::vector<evo::EffectAsset> nine = nine_random(cls, rng);
        f.reset_ms[static_cast<size_t>(c)] = ms_since(t0);
        evo::EffectAsset parent = nine[0];
        t0 = Clock::now();
        std::vector<evo::EffectAsset> kids = offspring(parent, 8, rng.next());
        f.generation_ms_fresh[static_cast<size_t>(c)] = ms_since(t0);
        for (int g = 1; g < 30; ++g) {  // a designer picking some child each generation
            parent = kids[static_cast<size_t>(g % 8)];
            kids = offspring(parent, 8, rng.next());
        }
        t0 = Clock::now();
        kids = offspring(kids[3], 8, rng.next());
        f.generation_ms_30[static_cast<size_t>(c)] = ms_since(t0);
        // The same 30 generations listening: a designer after a fixed effect (the reset's last).
        const evo::Descriptor aim = evo::describe(nine.back().effect);
        std::vector<evo::Gallery> history;
        std::vector<evo::EffectAsset> shown = nine;
        for (int g = 0; g <= 30; ++g) {  // the last one timed, describing the nine shown included
            if (g == 30) t0 = Clock::now();
            std::vector<double> dist;
            std::vector<evo::Descriptor> described(shown.size());
            for (size_t i = 0; i < shown.size(); ++i) {
                described[i] = evo::describe(shown[i].effect);
                dist.push_back(evo::descriptor_distance(described[i], aim));
            }
            shown = listening_nine(shown, dist, std::move(described), 1, 3, history, o.strength, rng.next());
        }
        f.listening_ms_30[static_cast<size_t>(c)] = ms_since(t0);
        f.listening_trusted[static_cast<size_t>(c)] = evo::estimate_designer(history).trusted();
    }
    return f;
}

EvolveSummary summarise(const EvolveFigures& f) {
    EvolveSummary out;
    const size_t judges = f.judges.size(), targets = f.targets.size();
    for (size_t s = 0; s < kStrategyCount; ++s) {
        if (!f.ran[s]) continue;
        for (auto* m : {&out.closed10, &out.closed20, &out.gap20, &out.spread20}) (*m)[s].assign(judges, 0.0);
        for (const TargetFigures& t : f.targets)
            for (size_t j = 0; j < judges; ++j) {
                out.closed10[s][j] += t.closed10[s][j] / static_cast<double>(targets);
                out.closed20[s][j] += t.closed20[s][j] / static_cast<double>(targets);
                out.gap20[s][j] += t.gap20[s][j] / static_cast<double>(targets);
            }
        // The spread over seeds of a run's share closed, averaged over the targets first.
        for (size_t j = 0; j < judges && targets > 0; ++j) {
            const size_t runs = f.targets[0].closed20_runs[s][j].size();
            std::vector<double> by_run(runs, 0.0);
            for (const TargetFigures& t : f.targets)
                for (size_t r = 0; r < runs; ++r) by_run[r] += t.closed20_runs[s][j][r] / static_cast<double>(targets);
            double mean = 0, var = 0;
            for (double x : by_run) mean += x / static_cast<double>(runs);
            for (double x : by_run) var += (x - mean) * (x - mean) / static_cast<double>(std::max<size_t>(1, runs - 1));
            out.spread20[s][j] = std::sqrt(var);
        }
    }
    auto ratio = [&](const std::array<std::vector<double>, kStrategyCount>& a, Strategy reference,
                     std::array<std::vector<double>, kStrategyCount>& to) {
        const std::vector<double>& b = a[static_cast<size_t>(reference)];
        for (size_t s = 0; s < kStrategyCount; ++s)
            for (size_t j = 0; j < a[s].size(); ++j)
                to[s].push_back(b.empty() ? std::numeric_limits<double>::quiet_NaN() : b[j] > 0 ? a[s][j] / b[j] : 0.0);
    };
    ratio(out.closed20, Strategy::Oracle, out.share_of_oracle);
    ratio(out.gap20, Strategy::Random, out.gap_over_random);
    return out;
}

}  // namespace neatfx::research
