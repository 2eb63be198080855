// Steering and evolve_toward (iec/session.h): the step a designer asks for, and the automatic
// run toward a target that one undo takes back.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "evo/descriptor.h"
#include "evo/variation.h"
#include "iec/session.h"
#include "io/effect_file.h"

namespace neatfx::iec {
namespace {

evo::EffectAsset target(const std::string& name) {
    return io::load_effect(std::string(NEATFX_SOURCE_DIR) + "/bench/targets/" + name + ".neatfx");
}

/// The median behaviour step of a generation's offspring (slots 1..8) from slot 0, its kept parent.
double median_step(const Session& s) {
    const evo::Descriptor parent = evo::describe(s.candidate(0).effect);
    std::vector<double> steps;
    for (int k = 1; k < kCandidates; ++k)
        steps.push_back(evo::descriptor_distance(evo::describe(s.candidate(k).effect), parent));
    std::sort(steps.begin(), steps.end());
    return steps[steps.size() / 2];
}

TEST(Steering, MoreLikeThisStepsLessAndSurpriseMeMoreThanTheStrengthAsSet) {
    double near = 0, as_set = 0, far = 0;
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        for (const Steer steer : {Steer::MoreLikeThis, Steer::AsSet, Steer::SurpriseMe}) {
            Session s(seed);
            s.select(0);
            ASSERT_EQ(s.new_generation(steer), "");
            EXPECT_EQ(s.candidate(0), s.generation(0).candidates[0]);  // the pick is kept
            (steer == Steer::MoreLikeThis ? near : steer == Steer::AsSet ? as_set : far) += median_step(s);
        }
    }
    EXPECT_LT(near, as_set);
    EXPECT_LT(as_set, far);
}

// Surprise me multiplies the strength as set: a strength the Evolve tab allowed to be typed (30,
// up to the most, 100) once made a strength breeding refused, thrown out of the editor (issue 19).
TEST(Steering, SurpriseMeAtAnyAcceptedStrengthBreedsAtTheMostStrength) {
    for (const fx::EffectClass cls : {fx::EffectClass::Beam, fx::EffectClass::Generic}) {
        for (const double strength : {30.0, evo::kMaxStrength}) {
            Session s(5, cls);
            EvolutionSettings e = s.evolution();
            e.strength = strength;
            ASSERT_EQ(s.set_evolution(e), "");
            s.select(3);
            EXPECT_EQ(s.new_generation(Steer::SurpriseMe), "") << strength;
            EXPECT_EQ(s.generation_count(), 2);
            EXPECT_EQ(s.candidate(0), s.generation(0).candidates[3]);  // the pick is kept
            for (int k = 1; k < kCandidates; ++k) EXPECT_EQ(fx::check_effect(s.candidate(k).effect.get()), "");
        }
    }
}

TEST(EvolveToward, GetsCloserAddsABranchAndOneUndoGoesBack) {
    Session s(4, fx::EffectClass::Generic);
    const evo::EffectAsset vortex = target("vortex");
    const int before = s.generation_count();
    std::vector<double> closest;
    ASSERT_EQ(s.evolve_toward(vortex.effect, 6, "vortex", &closest), "");
    ASSERT_EQ(closest.size(), 7u);  // the start and each generation
    EXPECT_LT(closest.back(), closest.front());
    for (size_t k = 1; k < closest.size(); ++k) EXPECT_LE(closest[k], closest[k - 1]) << "the pick is kept";
    EXPECT_EQ(s.generation_count(), before + 6);
    EXPECT_EQ(s.current(), before + 5);
    EXPECT_EQ(s.label(s.current()), "Gen " + std::to_string(before + 5) + " (from " + std::to_string(before + 4) + ", toward vortex)");
    ASSERT_EQ(s.selection().size(), 1u);  // handed back with the closest selected
    EXPECT_EQ(s.generation(1).parent, 0);
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), 0);
    ASSERT_EQ(s.redo(), "");
    EXPECT_EQ(s.current(), before + 5);
}

TEST(EvolveToward, ATargetOfAnotherClassStartsFromAResetOfIt) {
    Session s(5, fx::EffectClass::Generic);
    ASSERT_EQ(s.evolve_toward(target("lightning").effect, 2, "lightning"), "");
    EXPECT_EQ(s.candidate(0).effect->cls, fx::EffectClass::Beam);
    EXPECT_EQ(s.generation(1).origin, Origin::Random);
    EXPECT_EQ(s.generation(1).parent, -1);
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), 0);
    EXPECT_EQ(s.candidate(0).effect->cls, fx::EffectClass::Generic);
}

TEST(EvolveToward, IsDeterministicAndRefusesABadLength) {
    Session a(6), b(6);
    const evo::EffectAsset burst = target("burst");
    ASSERT_EQ(a.evolve_toward(burst.effect, 3, "burst"), "");
    ASSERT_EQ(b.evolve_toward(burst.effect, 3, "burst"), "");
    for (int k = 0; k < kCandidates; ++k) EXPECT_EQ(a.candidate(k), b.candidate(k));
    EXPECT_NE(a.evolve_toward(burst.effect, 0, "burst"), "");
    EXPECT_NE(a.evolve_toward(burst.effect, kMaxEvolveGenerations + 1, "burst"), "");
}

}  // namespace
}  // namespace neatfx::iec
