// The step policy (evo/step.h): its defaults, its validator and the derived variants the
// editor's buttons, `neatfx offspring --steer` and nfx_effect_offspring_steered ask for.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "evo/step.h"

namespace neatfx::evo {
namespace {

TEST(StepSettings, TheDefaultsAreValidAndTheMediumChange) {
    const StepSettings s;
    EXPECT_EQ(validate_step(s), "");
    EXPECT_EQ(s.strength, kMediumChange);
    EXPECT_FALSE(s.fine_tune);
    EXPECT_EQ(s.behaviour_step(), 1.0);
    EXPECT_EQ(step_of(BreedSettings{}), s) << "a new breeder's step is the default step";
}

TEST(StepSettings, TheVariantsScaleTheStepAndKeepTheRest) {
    StepSettings s;
    s.strength = kLargeChange;
    EXPECT_DOUBLE_EQ(s.more_like_this().strength, kLargeChange / 3.0);
    EXPECT_DOUBLE_EQ(s.surprise_me().strength, kLargeChange * 4.0);
    EXPECT_TRUE(s.fine_tuned().fine_tune);
    EXPECT_DOUBLE_EQ(s.fine_tuned().behaviour_step(), kLargeChange * 0.5);
    EXPECT_EQ(s.fine_tuned().strength, s.strength);
    EXPECT_EQ(s.steered(Steer::AsSet), s);
    EXPECT_EQ(s.steered(Steer::MoreLikeThis), s.more_like_this());
    EXPECT_EQ(s.steered(Steer::SurpriseMe), s.surprise_me());
    EXPECT_EQ(s.steered(Steer::FineTune), s.fine_tuned());
    for (Steer st : {Steer::AsSet, Steer::FineTune, Steer::MoreLikeThis, Steer::SurpriseMe}) {
        EXPECT_EQ(validate_step(s.steered(st)), "") << steer_name(st);
        EXPECT_EQ(s.steered(st).ladder, s.ladder) << steer_name(st);
    }
    s.strength = 60.0;
    EXPECT_EQ(s.surprise_me().strength, kMaxStrength) << "capped where validate_breed stops";
}

TEST(StepSettings, TheValidatorNamesTheField) {
    const auto refused = [](auto change, const char* field) {
        StepSettings s;
        change(s);
        const std::string err = validate_step(s);
        EXPECT_NE(err.find(field), std::string::npos) << err;
    };
    refused([](StepSettings& s) { s.strength = std::nan(""); }, "step.strength");
    refused([](StepSettings& s) { s.strength = -0.1; }, "step.strength");
    refused([](StepSettings& s) { s.strength = kMaxStrength * 2; }, "step.strength");
    refused([](StepSettings& s) { s.fine_tune_share = 0.0; }, "step.fine_tune_share");
    refused([](StepSettings& s) { s.more_like_this_share = 1.0; }, "step.more_like_this_share");
    refused([](StepSettings& s) { s.surprise_me_share = 0.5; }, "step.surprise_me_share");
    refused([](StepSettings& s) { s.ladder = std::numeric_limits<double>::infinity(); }, "step.ladder");
    refused([](StepSettings& s) { s.ladder = 0.5; }, "step.ladder");
}

TEST(StepSettings, ABreedersStepRoundTrips) {
    BreedSettings b;
    b.strength = kSmallChange;
    b.refine = true;
    const StepSettings s = step_of(b);
    EXPECT_EQ(s.strength, kSmallChange);
    EXPECT_TRUE(s.fine_tune);
    EXPECT_EQ(with_step(BreedSettings{}, s), b);
    EXPECT_EQ(with_step(b, s.more_like_this()).strength, kSmallChange / 3.0);
}

TEST(Steer, NamesRoundTripAndUnknownOnesAreRefused) {
    for (int i = 0; i < kSteerCount; ++i) {
        const auto st = static_cast<Steer>(i);
        EXPECT_EQ(steer_from_name(steer_name(st)), st);
    }
    EXPECT_EQ(steer_from_name("fine-tune"), Steer::FineTune);
    EXPECT_EQ(steer_from_name("surprise me"), std::nullopt);
    EXPECT_EQ(change_words(0.0), "no change");
    EXPECT_EQ(change_words(kSmallChange), "small change");
    EXPECT_EQ(change_words(kMediumChange), "medium change");
    EXPECT_EQ(change_words(kLargeChange), "large change");
}

}  // namespace
}  // namespace neatfx::evo
