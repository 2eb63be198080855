// Guided variation (evo/variation.h): the nine are picked from a pool to be no duds, unlike each
// other, and about the asked step from their parent.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "evo/descriptor.h"
#include "evo/reset.h"
#include "evo/variation.h"

namespace neatfx::evo {
namespace {

std::vector<EffectAsset> reset_of(fx::EffectClass cls, uint64_t seed) {
    return editor_reset(cls, fx::default_settings(cls), BreedSettings{}, 9, seed);
}

TEST(DudReason, NamesWhatMakesADud) {
    Descriptor d;
    d.at.front().alive = d.at.back().alive = 0.5f;
    d.at.front().brightness = d.at.back().brightness = 0.8f;
    d.at.back().speed = 1.0f;
    d.at.back().extent = 1.0f;
    d.at.back().coverage = 0.5f;
    EXPECT_STREQ(dud_reason(d), "");
    Descriptor x = d;
    x.finite = false;
    EXPECT_STREQ(dud_reason(x), "not finite");
    x = d, x.at.back().alive = 0.0f;
    EXPECT_STREQ(dud_reason(x), "nothing to see");
    x = d, x.at.back().speed = 0.0f, x.at.back().extent = 0.0f;
    EXPECT_STREQ(dud_reason(x), "frozen");
    x = d, x.at.back().alive = 0.02f;
    EXPECT_STREQ(dud_reason(x), "everything gone at once");
    x = d, x.at.front().brightness = x.at.back().brightness = 0.01f;
    EXPECT_STREQ(dud_reason(x), "too dark to see");
    x = d, x.at.back().coverage = 0.01f;
    EXPECT_STREQ(dud_reason(x), "too faint to see");
}

TEST(Variation, AResetIsDeterministicAndHasNoDudsAndSeveralKinds) {
    for (int c = 0; c < fx::kEffectClassCount; ++c) {
        const auto cls = static_cast<fx::EffectClass>(c);
        const std::vector<EffectAsset> a = reset_of(cls, 10), b = reset_of(cls, 10);
        ASSERT_EQ(a.size(), 9u);
        EXPECT_EQ(a, b);
        std::set<MotionKind> kinds;
        for (const auto& e : a) {
            const Descriptor d = describe(e.effect);
            EXPECT_STREQ(dud_reason(d), "") << fx::class_name(cls);
            kinds.insert(classify(d));
            EXPECT_EQ(e.effect->cls, cls);
        }
        EXPECT_GE(kinds.size(), 3u) << fx::class_name(cls);
    }
}

TEST(Variation, AResetsPicksAreFartherApartThanPlainRandomOnes) {
    double picked = 0, plain = 0;
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        const auto mean_pairwise = [](const std::vector<EffectAsset>& nine) {
            std::vector<Descriptor> d;
            for (const auto& e : nine) d.push_back(describe(e.effect));
            double sum = 0;
            for (size_t i = 0; i < d.size(); ++i)
                for (size_t j = i + 1; j < d.size(); ++j) sum += descriptor_distance(d[i], d[j]);
            return sum / 36.0;
        };
        picked += mean_pairwise(reset_of(fx::EffectClass::Generic, seed));
        Rng rng(seed);
        plain += mean_pairwise(reset_candidates(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic),
                                                {}, 9, rng, false));
    }
    EXPECT_GT(picked, 1.05 * plain);
}

TEST(Variation, OffspringAreNoDudsNoCopiesAndDeterministic) {
    const std::vector<EffectAsset> reset = reset_of(fx::EffectClass::Generic, 20);
    const EffectAsset& parent = reset[0];
    const double floor = noise_floor(parent.effect);
    const Descriptor pd = describe(parent.effect);
    const std::vector<EffectAsset> kids = editor_offspring(std::span(&parent, 1), 8, BreedSettings{}, 5);
    EXPECT_EQ(kids, editor_offspring(std::span(&parent, 1), 8, BreedSettings{}, 5));
    ASSERT_EQ(kids.size(), 8u);
    for (const auto& k : kids) {
        const Descriptor d = describe(k.effect);
        EXPECT_STREQ(dud_reason(d), "");
        EXPECT_GT(descriptor_distance(d, pd), floor) << "a copy of the parent";
        // A mutant's one parent, or a reset immigrant's two: the parent and a fresh candidate.
        ASSERT_FALSE(k.lineage.parents.empty());
        EXPECT_LE(k.lineage.parents.size(), 2u);
        EXPECT_EQ(std::count(k.lineage.parents.begin(), k.lineage.parents.end(), parent.lineage.id), 1);
    }
}

TEST(Variation, ATenthOfAPoolAreResetImmigrantsDeterministicInTheSeed) {
    const std::vector<EffectAsset> reset = reset_of(fx::EffectClass::Plane, 50);
    const EffectAsset& parent = reset[0];
    auto pool_of = [&](const BreedSettings& b, uint64_t seed) {
        Rng rng(seed);
        return breeding_pool(std::span(&parent, 1), 40, b, 1.0, 0, rng);
    };
    const std::vector<PoolMember> pool = pool_of(BreedSettings{}, 3);
    ASSERT_EQ(pool.size(), 40u);
    size_t immigrants = 0;
    for (size_t k = 0; k < pool.size(); ++k) {
        const auto& parents = pool[k].child.lineage.parents;
        EXPECT_EQ(pool[k].parent, 0u);
        EXPECT_EQ(fx::check_effect(pool[k].child.effect.get()), "");
        ASSERT_GE(parents.size(), 1u);
        EXPECT_EQ(std::count(parents.begin(), parents.end(), parent.lineage.id), 1);
        if (parents.size() == 2) ++immigrants;
    }
    EXPECT_EQ(immigrants, 40 / kImmigrantEvery);
    const std::vector<PoolMember> again = pool_of(BreedSettings{}, 3), other = pool_of(BreedSettings{}, 4);
    for (size_t k = 0; k < pool.size(); ++k) EXPECT_EQ(pool[k].child, again[k].child);
    size_t same = 0;
    for (size_t k = 0; k < pool.size(); ++k) same += pool[k].child.effect == other[k].child.effect;
    EXPECT_LT(same, pool.size());
    BreedSettings refine;
    refine.refine = true;
    for (const PoolMember& m : pool_of(refine, 3)) EXPECT_EQ(m.child.lineage.parents.size(), 1u) << "refine: weights only";
}

TEST(Variation, StrengthSetsTheStepFromTheParent) {
    // The median behaviour step grows with the strength: small < medium < large.
    const std::vector<EffectAsset> reset = reset_of(fx::EffectClass::Generic, 30);
    std::vector<double> median;
    for (const double strength : {0.5, 1.0, 2.0}) {
        std::vector<double> steps;
        for (int p = 0; p < 3; ++p) {
            const EffectAsset& parent = reset[static_cast<size_t>(p)];
            const Descriptor pd = describe(parent.effect);
            BreedSettings b;
            b.strength = strength;
            for (const auto& k : editor_offspring(std::span(&parent, 1), 8, b, 9))
                steps.push_back(descriptor_distance(describe(k.effect), pd) / noise_floor(parent.effect));
        }
        std::sort(steps.begin(), steps.end());
        median.push_back(steps[steps.size() / 2]);
    }
    EXPECT_LT(median[0], median[1]);
    EXPECT_LT(median[1], median[2]);
}

TEST(Variation, StrengthZeroGivesClonesAndBadStrengthIsRefused) {
    const std::vector<EffectAsset> reset = reset_of(fx::EffectClass::Beam, 40);
    BreedSettings b;
    b.strength = 0.0;
    for (const auto& k : editor_offspring(std::span(&reset[0], 1), 3, b, 1))
        EXPECT_EQ(k.effect, reset[0].effect);
    b.strength = -1.0;
    EXPECT_THROW(editor_offspring(std::span(&reset[0], 1), 3, b, 1), BreedError);
    EXPECT_THROW(editor_offspring(std::span<const EffectAsset>(), 3, BreedSettings{}, 1), BreedError);
}

}  // namespace
}  // namespace neatfx::evo
