// The designer model (evo/designer_model.h): under a simulated designer who always picks what is
// closest to a hidden target, the estimate moves from the last pick toward that target, predicts
// the picks better than chance, and rejections push it away from what was rejected; the nine bred
// by it hold no near-copy of a rejected candidate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "evo/designer_model.h"
#include "evo/reset.h"
#include "evo/variation.h"

namespace neatfx::evo {
namespace {

/// A made-up descriptor from a few look parameters (colour, speed, extent, swirl, rise, where the
/// elements are), so galleries can be drawn around a point without simulating.
struct Look {
    std::array<double, 9> p{};  // r g b, speed, extent, swirl, rise, density centre x, y
};

Descriptor descriptor_of(const Look& l) {
    Descriptor d;
    for (Snapshot& s : d.at) {
        s.colour = {static_cast<float>(l.p[0]), static_cast<float>(l.p[1]), static_cast<float>(l.p[2])};
        for (auto& band : s.colour_by_radius) band = s.colour;
        s.speed = static_cast<float>(std::exp(l.p[3]));
        s.extent = static_cast<float>(std::exp(l.p[4]));
        s.swirl = static_cast<float>(std::tanh(l.p[5]));
        s.rise = static_cast<float>(std::tanh(l.p[6]));
        s.alive = 0.5f;
        s.anisotropy = 0.5f;
        for (auto& h : s.density) {  // a blob of shares around (x, y) of the 4x4 grid
            double sum = 0;
            for (int c = 0; c < kGridCells; ++c) {
                const double dx = c % kGridSide - l.p[7], dy = c / kGridSide - l.p[8];
                sum += h[static_cast<size_t>(c)] = static_cast<float>(std::exp(-(dx * dx + dy * dy)));
            }
            for (float& v : h) v = static_cast<float>(v / sum);
        }
    }
    for (auto& band : d.colour_by_age) band = d.at[0].colour;
    return d;
}

Look near(const Look& from, double sigma, Rng& rng) {
    Look l = from;
    for (double& v : l.p) v += sigma * rng.normal();
    for (size_t k = 0; k < 3; ++k) l.p[k] = std::clamp(l.p[k], 0.0, 1.0);
    return l;
}

/// A designer after `target`: eight galleries of nine drawn around the last favourite, each
/// answered with the `picks` closest (closest first) and the `rejects` farthest.
std::vector<Gallery> simulated_history(const Look& start, const Descriptor& target, size_t picks, size_t rejects,
                                       uint64_t seed, int galleries = 8) {
    Rng rng(seed);
    std::vector<Gallery> history;
    Look at = start;
    for (int g = 0; g < galleries; ++g) {
        std::vector<Look> looks = {at};
        for (int k = 1; k < 9; ++k) looks.push_back(near(at, 0.25, rng));
        Gallery gal;
        std::vector<double> dist;
        for (const Look& l : looks) {
            gal.shown.push_back(descriptor_of(l));
            dist.push_back(descriptor_distance(gal.shown.back(), target));
        }
        std::vector<size_t> order(9);
        std::iota(order.begin(), order.end(), size_t{0});
        std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return dist[a] < dist[b]; });
        gal.picked.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(picks));
        for (size_t r = 0; r < rejects; ++r) gal.rejected.push_back(order[8 - r]);
        at = looks[order[0]];
        history.push_back(std::move(gal));
    }
    return history;
}

double gap(std::span<const double> a, std::span<const double> b) {
    double s = 0;
    for (size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
    return std::sqrt(s);
}

/// The cosine between the move from `from` to `to` and the way from `from` to `want`.
double cosine(std::span<const double> to, std::span<const double> from, std::span<const double> want) {
    double dot = 0, a = 0, b = 0;
    for (size_t k = 0; k < to.size(); ++k) {
        dot += (to[k] - from[k]) * (want[k] - from[k]);
        a += (to[k] - from[k]) * (to[k] - from[k]);
        b += (want[k] - from[k]) * (want[k] - from[k]);
    }
    return dot / std::sqrt(std::max(1e-300, a * b));
}

Look start_look() { return Look{{0.8, 0.3, 0.1, 0.0, 0.0, 0.0, 0.0, 1.5, 1.5}}; }
Look target_look() { return Look{{0.1, 0.4, 0.9, 1.0, 0.8, 1.5, 1.0, 2.5, 0.5}}; }

TEST(DesignerModel, TheEstimateMovesFromTheLastPickTowardTheTarget) {
    // The features are many and the choices few, so the estimate also moves along directions the
    // picks did not pin down: it must move toward the target (a positive share of its move points
    // there), not all the way.
    const Descriptor target = descriptor_of(target_look());
    for (uint64_t seed = 1; seed <= 4; ++seed) {
        const std::vector<Gallery> h = simulated_history(start_look(), target, 1, 0, seed);
        const DesignerEstimate est = estimate_designer(h);
        ASSERT_EQ(est.target.size(), model_features(target).size());
        const std::vector<double> want = est.scaled(target);
        const std::vector<double> last = est.scaled(h.back().shown[h.back().picked[0]]);
        EXPECT_GT(cosine(est.target, last, want), 0.0) << "seed " << seed;
        EXPECT_TRUE(est.trusted()) << "seed " << seed << ": trust " << est.trust;
        EXPECT_EQ(est.checks, 3u);
    }
}

TEST(DesignerModel, RankingsAndRejectionsAreReadAndRejectionsPushItAway) {
    const Descriptor target = descriptor_of(target_look());
    double cost_a = 0, cost_b = 0;  // over the seeds: the rejected of each last gallery
    for (uint64_t seed = 1; seed <= 4; ++seed) {
        const std::vector<Gallery> one = simulated_history(start_look(), target, 1, 0, seed);
        std::vector<Gallery> ranked = one, rejecting = one;  // the same galleries, answered with more
        for (size_t i = 0; i < one.size(); ++i) {
            std::vector<size_t> order(9);
            std::iota(order.begin(), order.end(), size_t{0});
            const Gallery& g = one[i];
            std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
                return descriptor_distance(g.shown[a], target) < descriptor_distance(g.shown[b], target);
            });
            ranked[i].picked = rejecting[i].picked = {order[0], order[1], order[2]};
            rejecting[i].rejected = {order[8], order[7], order[6]};
        }
        const DesignerEstimate a = estimate_designer(ranked), b = estimate_designer(rejecting);
        EXPECT_TRUE(a.trusted()) << "seed " << seed << ": trust " << a.trust;
        EXPECT_TRUE(b.trusted()) << "seed " << seed << ": trust " << b.trust;
        const std::vector<double> last = a.scaled(one.back().shown[one.back().picked[0]]);
        EXPECT_GT(cosine(a.target, last, a.scaled(target)), 0.0) << "seed " << seed;
        EXPECT_GT(cosine(b.target, last, b.scaled(target)), 0.0) << "seed " << seed;
        // The estimate that read the rejections lies farther from them (the features are scaled
        // alike in both: the same galleries).
        for (size_t r : rejecting.back().rejected) {
            cost_a += gap(a.target, a.scaled(one.back().shown[r]));
            cost_b += gap(b.target, b.scaled(one.back().shown[r]));
        }
    }
    EXPECT_GT(cost_b, cost_a);
}

TEST(DesignerModel, NoHistoryOrNoPickIsNoEstimateAndNotTrusted) {
    EXPECT_TRUE(estimate_designer({}).target.empty());
    Gallery g;
    g.shown = {descriptor_of(start_look()), descriptor_of(target_look())};
    EXPECT_FALSE(estimate_designer(std::span(&g, 1)).trusted());
    g.picked = {7};  // out of range: read as no answer
    EXPECT_TRUE(estimate_designer(std::span(&g, 1)).target.empty());
}

TEST(DesignerModel, ItIsDeterministicAndReadsOnlyTheRecentHistory) {
    const Descriptor target = descriptor_of(target_look());
    const std::vector<Gallery> h = simulated_history(start_look(), target, 3, 3, 5, 16);
    const DesignerEstimate a = estimate_designer(h), b = estimate_designer(h);
    EXPECT_EQ(a.target, b.target);
    EXPECT_EQ(a.weight, b.weight);
    const DesignerEstimate recent = estimate_designer(std::span(h).subspan(h.size() - kModelHistory));
    EXPECT_EQ(a.target, recent.target);
}

TEST(DesignerModel, ListeningOffspringOfferNoNearCopyOfARejectedCandidate) {
    const std::vector<EffectAsset> nine = editor_reset(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic),
                                                       BreedSettings{}, 9, 3);
    const EffectAsset& parent = nine[0];
    // Reject the parent's first offspring: a second call with the same seed breeds the same pool,
    // so without the rejection that child would be offered again.
    const std::vector<EffectAsset> plain = editor_offspring(std::span(&parent, 1), 8, BreedSettings{}, 11);
    Listening l;
    for (size_t k = 0; k < 3; ++k) l.rejected.push_back(describe(plain[k].effect));
    const std::vector<EffectAsset> kids = editor_offspring(std::span(&parent, 1), 8, BreedSettings{}, 11, nullptr, &l);
    ASSERT_EQ(kids.size(), 8u);
    const double floor = noise_floor(parent.effect);
    for (const EffectAsset& k : kids) {
        const Descriptor d = describe(k.effect);
        for (const Descriptor& r : l.rejected) EXPECT_GT(descriptor_distance(d, r), floor);
    }
    // An untrusted model changes nothing else: the same seed without rejections gives today's nine.
    Listening empty;
    EXPECT_EQ(editor_offspring(std::span(&parent, 1), 8, BreedSettings{}, 11, nullptr, &empty), plain);
}

TEST(DesignerModel, ATrustedModelsNineHoldAStructuralMutantAndNoDuds) {
    // A designer after another reset's candidate, three generations of one pick, then the model.
    const std::vector<EffectAsset> nine = editor_reset(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic),
                                                       BreedSettings{}, 9, 4);
    const Descriptor aim = describe(nine[8].effect);
    std::vector<EffectAsset> shown = nine;
    std::vector<Gallery> history;
    Listening l;
    for (int g = 0; g < 5; ++g) {
        Gallery gal;
        size_t best = 0;
        for (size_t i = 0; i < shown.size(); ++i) {
            gal.shown.push_back(describe(shown[i].effect));
            if (descriptor_distance(gal.shown[i], aim) < descriptor_distance(gal.shown[best], aim)) best = i;
        }
        gal.picked = {best};
        history.push_back(gal);
        l = listen_to(history);
        const EffectAsset parent = shown[best];
        shown = {parent};
        for (auto& k : editor_offspring(std::span(&parent, 1), 8, BreedSettings{}, 20 + static_cast<uint64_t>(g), nullptr, &l))
            shown.push_back(std::move(k));
    }
    ASSERT_TRUE(l.model.trusted()) << "trust " << l.model.trust;
    const EffectAsset& parent = shown[0];
    int structural = 0;
    for (size_t i = 1; i < shown.size(); ++i) {
        const Descriptor d = describe(shown[i].effect);
        EXPECT_STREQ(dud_reason(d), "");
        EXPECT_GT(descriptor_distance(d, describe(parent.effect)), 0.0);
        const auto& a = shown[i].effect->genome;
        const auto& b = parent.effect->genome;
        structural += a.nodes.size() != b.nodes.size() || a.connections.size() != b.connections.size();
    }
    EXPECT_GE(structural, 1);
}

}  // namespace
}  // namespace neatfx::evo
