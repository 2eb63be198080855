// Pins (evo/pins.h): a gene the designer set by hand is held at their value by every way of
// breeding (mutants, crossovers, reset immigrants, clones, refine, the editor's picks) and by
// resets, while the unpinned genes still vary.
#include <gtest/gtest.h>

#include <set>
#include <string_view>
#include <vector>

#include "evo/breed.h"
#include "evo/genes.h"
#include "evo/pins.h"
#include "evo/reset.h"
#include "evo/variation.h"
#include "fx/layout.h"
#include "fx/settings_schema.h"
#include "neat/genome.h"
#include "tests/evo/sample_assets.h"

namespace neatfx::evo {
namespace {

using testing::sample_effect;

const fx::SettingField& row(std::string_view key) { return *fx::find_setting(key); }

/// A pin of row `key` at `value` (a Choice's index).
Pin pin(std::string_view key, double value) { return Pin{&row(key), value}; }

/// `base` with its motion frame `frame`, the genome refitted to the frame's outputs.
EffectAsset with_frame(const EffectAsset& base, fx::VelocityFrame frame) {
    fx::Effect e = base.effect.edit();
    e.settings.velocity_frame = frame;
    Rng rng(3);
    e.genome = fit_to_layout(e.genome, fx::effect_layout(e), 1.0, rng);
    EffectAsset out = base;
    out.effect = fx::CheckedEffect::check_or_throw(std::move(e));
    return out;
}

constexpr double kSphere = static_cast<double>(fx::VelocityFrame::Sphere);

/// The child holds the pins (the sphere frame and the shortest life) and is valid: check_effect
/// requires the network's outputs to be the sphere frame's.
void expect_pinned(const EffectAsset& child, const char* how, uint64_t seed) {
    const fx::Effect& e = child.effect.get();
    ASSERT_EQ(fx::check_effect(e), "") << how << " " << seed;
    EXPECT_EQ(e.settings.velocity_frame, fx::VelocityFrame::Sphere) << how << " " << seed;
    EXPECT_EQ(e.settings.ttl_min, 2.75f) << how << " " << seed;
    EXPECT_GE(e.settings.ttl_max, 2.75f) << how << " " << seed;
}

// Many seeds, every operator: each child of a pinned parent keeps the pins, and the unpinned
// genes still change (each gene row the class uses changes in some child).
TEST(Pins, EveryOffspringKeepsThePinnedGenesAndTheOthersStillChange) {
    const EffectAsset a = with_frame(sample_effect(fx::EffectClass::Generic, 11), fx::VelocityFrame::Cartesian);
    const EffectAsset b = with_frame(sample_effect(fx::EffectClass::Generic, 12), fx::VelocityFrame::Cylinder);
    BreedSettings breed;
    breed.pins = {pin("ttl_min", 2.75), pin("velocity_frame", kSphere)};
    ASSERT_EQ(check_pins(breed.pins, fx::EffectClass::Generic), "");
    std::set<std::string_view> changed;
    auto note_changes = [&](const EffectAsset& child, const EffectAsset& parent) {
        for (const fx::SettingField& f : fx::settings_schema())
            if (f.type != fx::FieldType::Text &&
                fx::field_value(child.effect->settings, f) != fx::field_value(parent.effect->settings, f))
                changed.insert(f.key);
    };
    const EffectAsset pair[] = {a, b};
    for (uint64_t seed = 0; seed < 400; ++seed) {
        BreedSettings strong = breed;
        strong.strength = 3.0;
        const EffectAsset m = mutate(a, strong, seed);
        expect_pinned(m, "mutant", seed);
        note_changes(m, a);
        const EffectAsset x = offspring(pair, strong, seed);
        expect_pinned(x, "crossover", seed);
        note_changes(x, x.lineage.parents[0] == a.lineage.id ? a : b);
    }
    for (const fx::SettingField& f : fx::settings_schema()) {
        if (!is_gene(f) || !f.applies_to(fx::EffectClass::Generic) || f.key == "ttl_min" || f.key == "velocity_frame") continue;
        EXPECT_TRUE(changed.count(f.key)) << "unpinned gene " << f.key << " never changed";
    }

    // Clones (strength 0) and refine take the pins too; refine changes nothing else.
    BreedSettings clone = breed;
    clone.strength = 0.0;
    expect_pinned(mutate(a, clone, 1), "clone", 1);
    BreedSettings refine = breed;
    refine.refine = true;
    const EffectAsset r = mutate(a, refine, 2);
    expect_pinned(r, "refine", 2);
    fx::EffectSettings want = a.effect->settings;
    apply_pins(want, breed.pins);
    EXPECT_EQ(r.effect->settings, want);

    // The breeding pool (mutants, crossovers, every tenth a reset immigrant) and its picks.
    Rng rng(5);
    for (int round = 0; round < 2; ++round)
        for (const PoolMember& p : breeding_pool(pair, 40, breed, 1.0, round, rng)) expect_pinned(p.child, "pool", 0);
    for (const EffectAsset& k : editor_offspring(std::span(&a, 1), 8, breed, 9)) expect_pinned(k, "editor pick", 9);
}

TEST(Pins, AResetDrawsEveryOtherGeneAndKeepsThePins) {
    BreedSettings breed;
    breed.pins = {pin("ttl_min", 2.75), pin("velocity_frame", kSphere)};
    Rng rng(8);
    const std::vector<EffectAsset> nine = reset_candidates(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic),
                                                           {}, 30, rng, false, breed.pins);
    std::set<float> speeds;
    for (const EffectAsset& c : nine) {
        expect_pinned(c, "reset", 0);
        speeds.insert(c.effect->settings.speed_scale);
    }
    EXPECT_GT(speeds.size(), 10u) << "the unpinned genes are still drawn";
    for (const EffectAsset& c : editor_reset(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic), breed, 9, 4))
        expect_pinned(c, "editor reset", 4);
    // Without pins the draws are what they were (the pins take no randomness).
    Rng r1(8), r2(8);
    const auto plain = reset_candidates(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic), {}, 3, r1);
    const auto none = reset_candidates(fx::EffectClass::Generic, fx::default_settings(fx::EffectClass::Generic), {}, 3, r2,
                                       false, Pins{});
    EXPECT_EQ(plain, none);
}

TEST(Pins, TheEmissionPatternIsPinnedAsOneGene) {
    fx::EffectSettings s = fx::default_settings(fx::EffectClass::Generic);
    s.emission_rate = 500.0f;
    const fx::SettingField* rate[] = {&row("emission_rate")};
    const Pins pins = pin_fields({}, rate, s, fx::EffectClass::Generic);
    ASSERT_EQ(pins.size(), 3u);
    EXPECT_EQ(pins[0], pin("emission_rate", 500.0));
    EXPECT_EQ(pins[1], pin("burst_count", 0.0));
    EXPECT_EQ(pins[2], pin("burst_interval", 0.0));
    // Offspring stay a stream of 500 per second, even where a mutation would switch to bursts.
    BreedSettings breed;
    breed.strength = 4.0;
    breed.pins = pins;
    const EffectAsset parent = sample_effect(fx::EffectClass::Generic, 21);
    for (uint64_t seed = 0; seed < 300; ++seed) {
        const EffectAsset child = mutate(parent, breed, seed);
        ASSERT_EQ(child.effect->settings.emission_rate, 500.0f);
        ASSERT_EQ(child.effect->settings.burst_count, 0u);
    }
    EXPECT_TRUE(unpin(pins, "burst_interval").empty()) << "unpinning one row of the pattern unpins the pattern";
    // A pin of another row is replaced, not added; rows a class lacks are not pinned.
    Pins more = pin_fields(pins, rate, fx::default_settings(fx::EffectClass::Generic), fx::EffectClass::Generic);
    EXPECT_EQ(more.size(), 3u);
    EXPECT_EQ(more[0].value, 300.0);
    const fx::SettingField* curve[] = {&row("beam_curve"), &row("blend")};
    EXPECT_TRUE(pin_fields({}, curve, s, fx::EffectClass::Generic).empty()) << "a beam row and a fixed one";
}

TEST(Pins, ALifetimeKeepsTheOtherConsistent) {
    fx::EffectSettings s = fx::default_settings(fx::EffectClass::Generic);
    s.ttl_min = 1.0f, s.ttl_max = 2.0f;
    const Pin shortest[] = {pin("ttl_min", 3.0)};
    EXPECT_TRUE(apply_pins(s, shortest));
    EXPECT_EQ(s.ttl_min, 3.0f);
    EXPECT_EQ(s.ttl_max, 3.0f);
    s.ttl_min = 1.0f, s.ttl_max = 2.0f;
    const Pin longest[] = {pin("ttl_max", 0.5)};
    EXPECT_TRUE(apply_pins(s, longest));
    EXPECT_EQ(s.ttl_min, 0.5f);
    EXPECT_EQ(s.ttl_max, 0.5f);
    EXPECT_FALSE(apply_pins(s, longest)) << "already pinned: nothing changes";
}

TEST(Pins, BadPinsAreRefusedByName) {
    EXPECT_EQ(check_pins(std::vector<Pin>{pin("blend", 1)}, fx::EffectClass::Generic),
              "pins[0]: blend is the same for all nine, not a gene that can be pinned");
    EXPECT_EQ(check_pins(std::vector<Pin>{pin("beam_curve", 1)}, fx::EffectClass::Generic),
              "pins[0]: beam_curve is not a setting of the generic class");
    EXPECT_EQ(check_pins(std::vector<Pin>{pin("shape", 1), pin("shape", 2)}, fx::EffectClass::Generic),
              "pins[1]: shape is pinned twice");
    EXPECT_EQ(check_pins(std::vector<Pin>{pin("velocity_frame", 7)}, fx::EffectClass::Generic),
              "pins[0]: velocity_frame is pinned outside its range");
    EXPECT_EQ(check_pins(std::vector<Pin>{pin("shape", 1.5)}, fx::EffectClass::Generic), "pins[0]: shape is pinned at a fraction");
    EXPECT_EQ(check_pins(std::vector<Pin>{Pin{nullptr, 0}}, fx::EffectClass::Generic), "pins[0]: not a setting");
    BreedSettings breed;
    breed.pins = {pin("blend", 1)};
    EXPECT_THROW((void)mutate(sample_effect(fx::EffectClass::Generic, 1), breed, 1), BreedError);
}

}  // namespace
}  // namespace neatfx::evo
