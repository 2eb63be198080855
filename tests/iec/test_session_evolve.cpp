// Steering and evolve_toward (iec/session.h): the step a designer asks for, and the search
// toward a target whose nine one undo takes back, a cancel leaving the session as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <string>
#include <vector>

#include "evo/descriptor.h"
#include "evo/variation.h"
#include "iec/session.h"
#include "iec/session_file.h"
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

TEST(EvolveToward, TheSearchsNineEnterAsOneBranchAndOneUndoGoesBack) {
    Session s(4, fx::EffectClass::Generic);
    s.select(2);
    const evo::EffectAsset vortex = target("vortex");
    const std::array<evo::EffectAsset, kCandidates> before = s.generation(0).candidates;
    // What the session searches with, run beside it: the nine it enters are exactly these.
    const search::SearchResult direct = search::search_toward(vortex, s.toward_options(300, 0.0, vortex.effect->cls));
    ASSERT_EQ(s.evolve_toward(vortex, 300, 0.0, "vortex"), "");
    ASSERT_EQ(s.generation_count(), 2);
    ASSERT_EQ(s.current(), 1);
    EXPECT_EQ(s.generation(1).origin, Origin::Search);
    EXPECT_EQ(s.generation(1).parent, 0);
    EXPECT_EQ(s.label(1), "Gen 1 (from 0, toward vortex)");
    ASSERT_EQ(direct.candidates.size(), static_cast<size_t>(kCandidates));
    const evo::Descriptor want = evo::describe(vortex.effect);
    double last = 0.0;
    for (int k = 0; k < kCandidates; ++k) {
        EXPECT_EQ(s.candidate(k), direct.candidates[static_cast<size_t>(k)].asset) << k;
        const double d = evo::descriptor_distance(evo::describe(s.candidate(k).effect), want);
        EXPECT_GE(d, last) << "closest first, slot " << k;
        last = d;
    }
    EXPECT_LT(evo::descriptor_distance(evo::describe(s.candidate(0).effect), want), direct.start);
    ASSERT_EQ(std::vector<int>(s.selection().begin(), s.selection().end()), std::vector<int>{0});
    ASSERT_EQ(s.undo(), "");  // one step back to where it started, selection and all
    EXPECT_EQ(s.current(), 0);
    EXPECT_FALSE(s.can_undo());
    EXPECT_EQ(s.generation(0).candidates, before);
    EXPECT_EQ(std::vector<int>(s.selection().begin(), s.selection().end()), std::vector<int>{2});
    ASSERT_EQ(s.redo(), "");
    EXPECT_EQ(s.current(), 1);
    // The branch is part of the session file.
    const Session again = session_from_text(session_to_text(s));
    EXPECT_EQ(again.generation(1).origin, Origin::Search);
    EXPECT_EQ(again.label(1), s.label(1));
}

TEST(EvolveToward, ACancelLeavesTheSessionAsItWas) {
    Session s(7, fx::EffectClass::Generic);
    s.select(1);
    ASSERT_EQ(s.new_generation(), "");
    const std::string text = session_to_text(s);
    const uint64_t revision = s.revision();
    const evo::EffectAsset campfire = target("campfire");
    for (const int batches : {0, 2}) {  // cancelled before the first evaluation, and during the search
        std::atomic<bool> cancel{batches == 0};
        int seen = 0;
        const std::string err = s.evolve_toward(campfire, 5000, 0.0, "campfire", nullptr, [&](size_t, double) {
            if (++seen == batches) cancel = true;
        }, &cancel);
        EXPECT_EQ(err, "the search was cancelled: nothing changed");
        EXPECT_EQ(session_to_text(s), text) << "cancelled after " << batches << " batches";
        EXPECT_EQ(s.revision(), revision);
    }
    // The generator is untouched too: the next search is the one an uncancelled run makes.
    Session fresh = session_from_text(text);
    ASSERT_EQ(s.evolve_toward(campfire, 60, 0.0, "campfire"), "");
    ASSERT_EQ(fresh.evolve_toward(campfire, 60, 0.0, "campfire"), "");
    EXPECT_EQ(session_to_text(s), session_to_text(fresh));
}

TEST(EvolveToward, ATargetOfAnotherClassBecomesTheSessionsClassAndUndoTakesItBack) {
    Session s(5, fx::EffectClass::Generic);
    ASSERT_EQ(s.evolve_toward(target("lightning"), 60, 0.0, "lightning"), "");
    EXPECT_EQ(s.candidate(0).effect->cls, fx::EffectClass::Beam);
    EXPECT_EQ(s.cls(), fx::EffectClass::Beam);
    EXPECT_EQ(s.generation(1).parent, 0);
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), 0);
    EXPECT_EQ(s.cls(), fx::EffectClass::Generic);
}

TEST(EvolveToward, IsDeterministicAndRefusesWhatItCannotRun) {
    Session a(6), b(6);
    const evo::EffectAsset burst = target("burst");
    ASSERT_EQ(a.evolve_toward(burst, 80, 0.0, "burst"), "");
    ASSERT_EQ(b.evolve_toward(burst, 80, 0.0, "burst"), "");
    for (int k = 0; k < kCandidates; ++k) EXPECT_EQ(a.candidate(k), b.candidate(k));
    const std::string text = session_to_text(a);
    EXPECT_EQ(a.evolve_toward(burst, 0, 0.0, "burst"), "evolve toward: budget: give a number of evaluations or of seconds");
    EXPECT_EQ(a.evolve_toward(burst, 0, 0.01, "burst"), "evolve toward: seconds: must be in [0.1, 3600], got 0.01");
    search::SearchResult few;
    few.candidates.resize(3, {burst, 0.0});
    EXPECT_EQ(a.enter_search(few, "burst"), "the search found only 3 candidates: give it a larger budget");
    EXPECT_EQ(session_to_text(a), text);
}

}  // namespace
}  // namespace neatfx::iec
