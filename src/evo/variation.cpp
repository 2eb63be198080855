// Guided variation (evo/variation.h).
#include "evo/variation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "evo/reset.h"

namespace neatfx::evo {

namespace {

/// Describes every candidate, on the pool's threads when there is one.
std::vector<Descriptor> describe_all(std::span<const EffectAsset> cands, net::ThreadPool* pool) {
    std::vector<Descriptor> out(cands.size());
    if (pool && pool->size() > 1) {
        pool->run(cands.size(), [&](size_t i, size_t) { out[i] = describe(cands[i].effect); });
    } else {
        for (size_t i = 0; i < cands.size(); ++i) out[i] = describe(cands[i].effect);
    }
    return out;
}

/// Greedy farthest-point picks: each next pick is the candidate whose nearest already-chosen
/// neighbour (the `anchors` count as chosen) is farthest, weighted by how close its step from
/// its parent (`rel_step`, in units of the target step; empty for resets) is to the pick's rung of
/// a ladder from 1/`ladder` to `ladder` times the target (StepSettings::ladder), and by its
/// motion kind: a kind already shown weighs half per time shown, a blob a quarter and a straight
/// line (over 85% of the spread along one axis) a half (far-apart picks alone favour outliers,
/// which are mostly straight jets and blobs). Every group in `group` (e.g. the mutants of one
/// parent) gets a pick before any gets a second, while there are picks to give. A candidate
/// within `min_gap` of a pick (or an anchor) is a near-copy and never picked.
std::vector<size_t> spread_picks(const std::vector<Descriptor>& d, const std::vector<bool>& ok,
                                 const std::vector<double>& rel_step, const std::vector<const Descriptor*>& anchors,
                                 const std::vector<size_t>& group, double min_gap, size_t count, double ladder) {
    const size_t groups = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
    std::vector<bool> covered(groups, false);
    size_t uncovered = 0;  // groups with a good candidate and no pick yet
    for (size_t g = 0; g < groups; ++g)
        for (size_t i = 0; i < d.size(); ++i)
            if (ok[i] && group[i] == g) {
                ++uncovered;
                break;
            }
    std::vector<double> nearest(d.size(), std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < d.size(); ++i)
        for (const Descriptor* a : anchors) nearest[i] = std::min(nearest[i], descriptor_distance(d[i], *a));
    std::vector<size_t> picks;
    std::vector<bool> taken(d.size(), false);
    std::vector<MotionKind> kind(d.size());
    for (size_t i = 0; i < d.size(); ++i) kind[i] = classify(d[i]);
    std::array<int, kMotionKindCount> shown{};
    while (picks.size() < count) {
        size_t best = d.size();
        double best_score = -1.0;
        for (size_t i = 0; i < d.size(); ++i) {
            if (taken[i] || !ok[i] || nearest[i] < min_gap) continue;
            if (uncovered > 0 && covered[group[i]]) continue;
            const double spread = std::isinf(nearest[i]) ? 1e6 : nearest[i];
            const auto k = static_cast<size_t>(kind[i]);
            const double kind_weight = std::ldexp(kind[i] == MotionKind::Blob ? 0.25 : 1.0, -shown[k]) *
                                       (d[i].at.back().anisotropy > 0.85f ? 0.5 : 1.0);
            double step_score = 1.0;  // 1 on the pick's rung of the ladder
            if (!rel_step.empty()) {
                const double j = count > 1 ? 2.0 * static_cast<double>(picks.size()) / static_cast<double>(count - 1) - 1.0 : 0.0;
                const double rung = std::exp(std::log(ladder) * j);
                step_score = std::exp(-std::pow(std::log(rel_step[i] / rung), 2) / 0.5);
            }
            const double score = spread * step_score * kind_weight;
            if (score > best_score) best_score = score, best = i;
        }
        if (best == d.size()) break;
        taken[best] = true;
        ++shown[static_cast<size_t>(kind[best])];
        if (uncovered > 0 && !covered[group[best]]) covered[group[best]] = true, --uncovered;
        picks.push_back(best);
        for (size_t i = 0; i < d.size(); ++i) nearest[i] = std::min(nearest[i], descriptor_distance(d[i], d[best]));
    }
    return picks;
}

/// The Thompson-style draws of the model's target lie about this share of a gallery's spread
/// from the estimate (per feature), so the model's picks differ.
constexpr double kThompsonSpread = 0.5;

/// A structural mutant: more (or fewer) nodes or connection genes than its parent.
bool structural(const EffectAsset& child, const EffectAsset& parent) {
    const neat::Genome& a = child.effect->genome;
    const neat::Genome& b = parent.effect->genome;
    return a.nodes.size() != b.nodes.size() || a.connections.size() != b.connections.size();
}

/// A trusted model's picks: up to `model_picks` the good candidates closest to a draw of its
/// target each, then one structural mutant closest to the estimate; none within `gap` of an
/// anchor or an earlier pick.
std::vector<size_t> model_picks(const DesignerEstimate& model, const std::vector<Descriptor>& d,
                                const std::vector<bool>& ok, const std::vector<bool>& is_structural,
                                const std::vector<const Descriptor*>& anchors, double gap, size_t count, Rng& rng) {
    std::vector<std::vector<double>> x(d.size());
    for (size_t i = 0; i < d.size(); ++i)
        if (ok[i]) x[i] = model.scaled(d[i]);
    std::vector<size_t> picks;
    auto apart = [&](size_t i) {
        for (const Descriptor* a : anchors)
            if (descriptor_distance(d[i], *a) < gap) return false;
        for (size_t p : picks)
            if (p == i || descriptor_distance(d[i], d[p]) < gap) return false;
        return true;
    };
    auto closest = [&](const std::vector<double>& t, bool structural_only) {
        size_t best = d.size();
        double best_cost = 0;
        for (size_t i = 0; i < d.size(); ++i) {
            if (!ok[i] || (structural_only && !is_structural[i]) || !apart(i)) continue;
            const double c = model.cost(x[i], t);
            if (best == d.size() || c < best_cost) best = i, best_cost = c;
        }
        return best;
    };
    std::vector<double> t(model.target.size());
    for (size_t j = 0; j + 1 < count; ++j) {
        for (size_t k = 0; k < t.size(); ++k) t[k] = model.target[k] + kThompsonSpread * model.spread[k] * rng.normal();
        const size_t best = closest(t, false);
        if (best == d.size()) break;
        picks.push_back(best);
    }
    if (const size_t s = closest(model.target, true); s != d.size()) picks.push_back(s);
    return picks;
}

/// Resets: two picks closer than this (a typical noise floor, bench/targets) are near-copies.
constexpr double kResetGap = 0.1;

}  // namespace

const char* dud_reason(const Descriptor& d, const DudThresholds& t) {
    const Snapshot& a = d.at.front();
    const Snapshot& b = d.at.back();
    if (!d.finite) return "not finite";
    if (b.alive < t.min_alive) return "nothing to see";
    if (std::max(b.speed, b.extent) < t.min_motion) return "frozen";
    if (a.alive > 0.0f && b.alive < 0.05f * a.alive) return "everything gone at once";
    if (std::max(a.brightness, b.brightness) < t.min_brightness) return "too dark to see";
    if (b.coverage < t.min_coverage) return "too faint to see";
    return "";
}

double noise_floor(const fx::CheckedEffect& effect) {
    DescriptorOptions other;
    other.seed = 2;
    return descriptor_distance(describe(effect), describe(effect, other));
}

const size_t kImmigrantEvery = 10;

std::vector<PoolMember> breeding_pool(std::span<const EffectAsset> parents, size_t size,
                                      const BreedSettings& breed, double step, int round, Rng& rng) {
    // Mutants of each parent in turn, (with several parents) every third a crossover of a random
    // pair, every kImmigrantEvery-th a reset immigrant, each at a strength spread log-uniformly
    // around the designer's, so the behaviour steps cover the target from both sides.
    std::vector<PoolMember> out;
    for (size_t k = 0; k < size; ++k) {
        BreedSettings b = breed;
        const double spread = std::exp(rng.uniform(std::log(0.2), std::log(4.0)));
        b.strength = std::clamp(std::ldexp(breed.strength * spread * step, round), 0.02, 100.0);
        const size_t p = k % parents.size();
        if (!breed.refine && k % kImmigrantEvery == kImmigrantEvery - 1) {
            // Crossed with a fresh reset candidate (the parent's designer-fixed settings), then
            // mutated: a way out of the parent's traits that no small step reaches.
            const fx::Effect& pe = parents[p].effect.get();
            const EffectAsset pair[] = {parents[p], reset_candidates(pe.cls, pe.settings, breed.mutation.allowed_activations,
                                                                     1, rng, breed.paper_layouts)[0]};
            out.push_back({offspring(pair, b, rng.next()), p, p});
        } else if (parents.size() > 1 && k % 3 == 2) {
            EffectAsset child = offspring(parents, b, rng.next());
            size_t from = 0;
            for (size_t q = 0; q < parents.size(); ++q)
                if (!child.lineage.parents.empty() && parents[q].lineage.id == child.lineage.parents[0]) from = q;
            out.push_back({std::move(child), from, parents.size()});
        } else {
            out.push_back({mutate(parents[p], b, rng.next()), p, p});
        }
    }
    return out;
}

std::vector<EffectAsset> diverse_offspring(std::span<const EffectAsset> parents, size_t count,
                                           const BreedSettings& breed, const VariationOptions& o,
                                           uint64_t seed, net::ThreadPool* pool) {
    if (parents.empty()) throw BreedError("offspring: no parent");
    if (!(o.step > 0.0) || !std::isfinite(o.step)) throw BreedError("offspring: step must be finite and > 0");
    Rng rng(seed);
    std::vector<Descriptor> pd;
    std::vector<double> floor;
    for (const auto& p : parents) {
        pd.push_back(describe(p.effect));
        floor.push_back(std::max(noise_floor(p.effect), 1e-3));
    }
    // Pools until enough show a change (small weight-only steps of refine), each at twice the
    // strength of the one before, up to kMaxPools.
    constexpr int kMaxPools = 3;
    std::vector<EffectAsset> cands;
    std::vector<size_t> parent_of;  // the parent a candidate's step is measured from
    std::vector<size_t> group;      // the mutants of parent p are group p, the crossovers group P
    std::vector<Descriptor> d;
    std::vector<bool> ok, dud;
    std::vector<double> rel, step;
    size_t good = 0;
    const size_t n = std::max(o.pool, count);
    for (int round = 0; round < kMaxPools && good < count; ++round) {
        const size_t first = cands.size();
        for (PoolMember& m : breeding_pool(parents, n, breed, o.step, round, rng)) {
            cands.push_back(std::move(m.child));
            parent_of.push_back(m.parent);
            group.push_back(m.group);
        }
        const std::vector<Descriptor> more = describe_all(std::span(cands).subspan(first), pool);
        for (size_t i = first; i < cands.size(); ++i) {
            d.push_back(more[i - first]);
            const size_t p = parent_of[i];
            step.push_back(descriptor_distance(d[i], pd[p]));
            dud.push_back(*dud_reason(d[i]) != '\0');
            ok.push_back(!dud[i] && step[i] > floor[p]);  // no duds, no copies
            rel.push_back(step[i] / (kStepFloors * o.step * floor[p]));
            good += ok.back();
        }
    }
    std::vector<const Descriptor*> anchors;
    for (const auto& x : pd) anchors.push_back(&x);
    double gap = 0;  // the smallest parent noise floor: closer than that is a copy
    for (double x : floor) gap = gap == 0 ? x : std::min(gap, x);
    // What the designer rejected is never offered again: nothing within its parent's floor of it.
    std::vector<bool> banned(cands.size(), false);
    std::vector<size_t> picks;
    if (o.listening) {
        for (size_t i = 0; i < cands.size(); ++i)
            for (const Descriptor& r : o.listening->rejected)
                if (descriptor_distance(d[i], r) <= floor[parent_of[i]]) banned[i] = true, ok[i] = false;
        if (o.listening->model.trusted() && count > kModelPicks) {
            std::vector<bool> is_structural(cands.size());
            for (size_t i = 0; i < cands.size(); ++i) is_structural[i] = structural(cands[i], parents[parent_of[i]]);
            picks = model_picks(o.listening->model, d, ok, is_structural, anchors, gap, kModelPicks + 1, rng);
            for (size_t p : picks) anchors.push_back(&d[p]);
        }
    }
    std::vector<size_t> spread = spread_picks(d, ok, rel, anchors, group, gap, count - picks.size(), o.ladder);
    picks.insert(picks.end(), spread.begin(), spread.end());
    // Not enough good ones (a parent whose every mutant is a dud): fill with the rest, the ones
    // that are no dud first, each kind by its step from the parent, largest first.
    std::vector<size_t> rest;
    for (size_t i = 0; i < cands.size(); ++i)
        if (!banned[i] && std::find(picks.begin(), picks.end(), i) == picks.end()) rest.push_back(i);
    std::stable_sort(rest.begin(), rest.end(), [&](size_t a, size_t b) {
        return dud[a] != dud[b] ? dud[b] : step[a] > step[b];
    });
    for (size_t i = 0; picks.size() < count && i < rest.size(); ++i) picks.push_back(rest[i]);
    std::vector<EffectAsset> out;
    for (size_t i : picks) out.push_back(std::move(cands[i]));
    return out;
}

std::vector<EffectAsset> diverse_reset(fx::EffectClass cls, const fx::EffectSettings& settings,
                                       const BreedSettings& breed, size_t count, const VariationOptions& o,
                                       uint64_t seed, net::ThreadPool* pool) {
    Rng rng(seed);
    // Pools until `count` are no duds (a class or a set of activations that makes many duds gets
    // up to kMaxPools pools; after that the picks are filled with the rest).
    constexpr int kMaxPools = 4;
    std::vector<EffectAsset> cands;
    std::vector<Descriptor> d;
    std::vector<bool> ok;
    size_t good = 0;
    for (int round = 0; round < kMaxPools && good < count; ++round) {
        std::vector<EffectAsset> more =
            reset_candidates(cls, settings, breed.mutation.allowed_activations, std::max(o.pool, count), rng,
                             breed.paper_layouts, breed.pins);
        const std::vector<Descriptor> dm = describe_all(more, pool);
        for (size_t i = 0; i < more.size(); ++i) {
            cands.push_back(std::move(more[i]));
            d.push_back(dm[i]);
            ok.push_back(*dud_reason(dm[i]) == '\0');
            good += ok.back();
        }
    }
    std::vector<size_t> picks = spread_picks(d, ok, std::vector<double>(d.size(), 1.0), {}, {}, kResetGap, count, o.ladder);
    for (size_t i = 0; picks.size() < count && i < cands.size(); ++i)
        if (std::find(picks.begin(), picks.end(), i) == picks.end()) picks.push_back(i);
    std::vector<EffectAsset> out;
    for (size_t i : picks) out.push_back(std::move(cands[i]));
    return out;
}

std::vector<EffectAsset> editor_offspring(std::span<const EffectAsset> parents, size_t count,
                                          const BreedSettings& breed, uint64_t seed, net::ThreadPool* pool,
                                          const Listening* listening) {
    if (std::string err = validate_breed(breed); !err.empty()) throw BreedError(err);
    if (breed.strength <= 0.0) {  // clones, as evo::offspring makes them at strength 0
        Rng rng(seed);
        std::vector<EffectAsset> out;
        for (size_t k = 0; k < count; ++k) out.push_back(offspring(parents, breed, rng.next()));
        return out;
    }
    BreedSettings b = breed;
    b.strength = 1.0;  // the step is the variation's; the pool spreads the mutation strength
    const StepSettings step = step_of(breed);
    VariationOptions o;
    o.step = step.behaviour_step();
    o.ladder = step.ladder;
    o.listening = listening;
    return diverse_offspring(parents, count, b, o, seed, pool);
}

std::vector<EffectAsset> editor_generation(std::span<const EffectAsset> parents, size_t count, bool keep_first,
                                           const BreedSettings& breed, Steer steer, uint64_t seed,
                                           net::ThreadPool* pool, const Listening* listening) {
    if (parents.empty()) throw BreedError("offspring: no parent");
    std::vector<EffectAsset> out;
    if (keep_first && count > 0) out.push_back(parents[0]);
    const BreedSettings b = with_step(breed, step_of(breed).steered(steer));
    for (EffectAsset& k : editor_offspring(parents, count - out.size(), b, seed, pool, listening))
        out.push_back(std::move(k));
    return out;
}

std::optional<EffectAsset> aimed_mutant(const EffectAsset& parent, const BreedSettings& breed, const Listening& listening,
                                        uint64_t seed, net::ThreadPool* pool) {
    if (std::string err = validate_breed(breed); !err.empty()) throw BreedError(err);
    if (!listening.model.trusted()) return std::nullopt;
    Rng rng(seed);
    BreedSettings b = breed;
    b.strength = 1.0;  // as editor_offspring: the pool spreads the strength around the step
    const double step = step_of(breed).behaviour_step();
    std::vector<PoolMember> members = breeding_pool(std::span(&parent, 1), VariationOptions{}.pool, b, step, 1, rng);
    std::vector<EffectAsset> cands;
    for (PoolMember& m : members) cands.push_back(std::move(m.child));
    const std::vector<Descriptor> d = describe_all(cands, pool);
    const Descriptor pd = describe(parent.effect);
    const double floor = std::max(noise_floor(parent.effect), 1e-3);
    size_t best = cands.size();
    double best_cost = 0.0;
    for (size_t i = 0; i < cands.size(); ++i) {
        if (*dud_reason(d[i]) != '\0' || descriptor_distance(d[i], pd) <= floor) continue;
        bool off = true;
        for (const Descriptor& r : listening.rejected) off = off && descriptor_distance(d[i], r) > floor;
        if (!off) continue;
        const double c = listening.model.cost(listening.model.scaled(d[i]));
        if (best == cands.size() || c < best_cost) best = i, best_cost = c;
    }
    if (best == cands.size()) return std::nullopt;
    return std::move(cands[best]);
}

std::vector<EffectAsset> editor_reset(fx::EffectClass cls, const fx::EffectSettings& settings,
                                      const BreedSettings& breed, size_t count, uint64_t seed,
                                      net::ThreadPool* pool) {
    return diverse_reset(cls, settings, breed, count, {}, seed, pool);
}

}  // namespace neatfx::evo
