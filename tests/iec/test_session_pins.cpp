// Pins in the session (iec/session.h, Generation::pins): a gene set by hand in an edit is pinned,
// every way the session breeds keeps it, a reset of the class keeps it and one of another class
// drops it, and unpin, clear and undo / redo move the pins with the generations.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fx/settings_schema.h"
#include "iec/session.h"

namespace neatfx::iec {
namespace {

const fx::SettingField* const kFrame[] = {fx::find_setting("velocity_frame")};

/// Candidate `slot`'s settings with the cylinder frame, edited in and pinned as the panel does.
std::string set_cylinder(Session& s, int slot) {
    fx::EffectSettings v = s.candidate(slot).effect->settings;
    v.velocity_frame = fx::VelocityFrame::Cylinder;
    const int slots[] = {slot};
    return s.edit_candidates(slots, std::span(&v, 1), "Motion frame of " + std::to_string(slot + 1), kFrame);
}

/// The first slot whose frame is not the cylinder (-1: none).
int not_cylinder(const Session& s) {
    for (int k = 0; k < kCandidates; ++k)
        if (s.candidate(k).effect->settings.velocity_frame != fx::VelocityFrame::Cylinder) return k;
    return -1;
}

void expect_all_cylinder(const Session& s, const std::string& after) {
    for (int k = 0; k < kCandidates; ++k)
        EXPECT_EQ(s.candidate(k).effect->settings.velocity_frame, fx::VelocityFrame::Cylinder)
            << "candidate " << k << " after " << after;
}

const evo::Pin kCylinderPin{fx::find_setting("velocity_frame"), static_cast<double>(fx::VelocityFrame::Cylinder)};

TEST(SessionPins, AnEditPinsAndEveryWayOfBreedingKeepsThePin) {
    Session s(31, fx::EffectClass::Generic);
    const int slot = not_cylinder(s);
    ASSERT_GE(slot, 0);
    ASSERT_EQ(s.select(slot), "");
    ASSERT_EQ(set_cylinder(s, slot), "");
    ASSERT_EQ(s.generation_count(), 2) << "the edit is one undo step";
    ASSERT_EQ(std::vector<evo::Pin>(s.pins().begin(), s.pins().end()), std::vector<evo::Pin>{kCylinderPin});
    EXPECT_EQ(s.selection().front(), slot) << "the edited candidate stays selected";

    ASSERT_EQ(s.new_generation(), "");
    expect_all_cylinder(s, "N");
    for (const Steer steer : {Steer::MoreLikeThis, Steer::SurpriseMe}) {
        ASSERT_EQ(s.select(4), "");
        ASSERT_EQ(s.new_generation(steer), "");
        expect_all_cylinder(s, "a steered generation");
    }
    // A crossover with a parent of another frame (one from before the pin) still gives cylinders.
    ASSERT_EQ(s.go_to(1), "");
    ASSERT_EQ(s.select(slot), "");
    const int other = not_cylinder(s);
    ASSERT_GE(other, 0);
    ASSERT_EQ(s.toggle_select(other), "");
    ASSERT_EQ(s.new_generation(), "");
    expect_all_cylinder(s, "a crossover");
    EvolutionSettings e = s.evolution();
    e.refine = true;
    ASSERT_EQ(s.set_evolution(e), "");
    EXPECT_TRUE(s.evolution().pins.empty());
    ASSERT_EQ(s.select(2), "");
    ASSERT_EQ(s.new_generation(), "");
    expect_all_cylinder(s, "fine-tune");
    e.refine = false;
    ASSERT_EQ(s.set_evolution(e), "");
    // Evolve toward another effect of the class: every generation of the run.
    const int before = s.generation_count();
    const fx::CheckedEffect target = s.candidate(3).effect;
    ASSERT_EQ(s.evolve_toward(target, 2, "three"), "");
    for (int g = before; g < s.generation_count(); ++g)
        for (const auto& c : s.generation(g).candidates)
            EXPECT_EQ(c.effect->settings.velocity_frame, fx::VelocityFrame::Cylinder) << "evolve toward, generation " << g;
    EXPECT_EQ(s.pins().size(), 1u);
}

TEST(SessionPins, AResetKeepsThePinsOfItsClassAndAnotherClassDropsThem) {
    Session s(32, fx::EffectClass::Generic);
    const int slot = not_cylinder(s);
    ASSERT_GE(slot, 0);
    ASSERT_EQ(set_cylinder(s, slot), "");
    ASSERT_EQ(s.reset(), "");
    expect_all_cylinder(s, "R");
    EXPECT_EQ(s.pins().size(), 1u);
    ASSERT_EQ(s.reset_as(fx::EffectClass::Beam), "");
    EXPECT_TRUE(s.pins().empty()) << "a reset in another class starts over";
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.pins().size(), 1u) << "one undo brings back the class and its pins";
    EXPECT_EQ(s.cls(), fx::EffectClass::Generic);
}

TEST(SessionPins, UnpinAndClearAreUndoSteps) {
    Session s(33, fx::EffectClass::Generic);
    const int slot = not_cylinder(s);
    ASSERT_GE(slot, 0);
    ASSERT_EQ(s.select(slot), "");
    ASSERT_EQ(set_cylinder(s, slot), "");
    ASSERT_EQ(s.new_generation(), "");
    expect_all_cylinder(s, "N");
    const int bred = s.current();
    EXPECT_EQ(s.unpin("shape"), "") << "not pinned: nothing to do";
    EXPECT_EQ(s.current(), bred);
    ASSERT_EQ(s.unpin("velocity_frame"), "");
    EXPECT_TRUE(s.pins().empty());
    EXPECT_EQ(s.label(s.current()), "Gen " + std::to_string(s.current()) + " (edited from " + std::to_string(bred) +
                                        ": unpinned Motion frame)");
    for (int k = 0; k < kCandidates; ++k) EXPECT_EQ(s.candidate(k), s.generation(bred).candidates[static_cast<size_t>(k)]);
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.current(), bred);
    EXPECT_EQ(s.pins().size(), 1u) << "undo pins it again";
    ASSERT_EQ(s.redo(), "");
    EXPECT_TRUE(s.pins().empty());
    ASSERT_EQ(s.undo(), "");
    // Unpinned offspring may leave the cylinder again: over a few generations at a large step
    // some candidate's frame changes, which the pin had prevented.
    ASSERT_EQ(s.clear_pins(), "");
    EXPECT_TRUE(s.pins().empty());
    EXPECT_EQ(s.clear_pins(), "");
    const int cleared = s.current();
    EvolutionSettings e = s.evolution();
    e.strength = 4.0;
    ASSERT_EQ(s.set_evolution(e), "");
    bool left = false;
    for (int g = 0; g < 8 && !left; ++g) {
        ASSERT_EQ(s.select(static_cast<int>(g % 8) + 1), "");
        ASSERT_EQ(s.new_generation(Steer::SurpriseMe), "");
        left = not_cylinder(s) >= 0;
    }
    EXPECT_TRUE(left) << "with the pin cleared the frame can change again";
    EXPECT_TRUE(s.generation(cleared).pins.empty());
}

TEST(SessionPins, RestoreRefusesPinsTheClassCannotHave) {
    Session s(34, fx::EffectClass::Generic);
    SessionState st = s.state();
    st.generations[0].pins = {evo::Pin{fx::find_setting("beam_curve"), 1.0}};
    EXPECT_EQ(s.restore(st), "generations[0].pins[0]: beam_curve is not a setting of the generic class");
    st = s.state();
    st.evolution.pins = {kCylinderPin};
    EXPECT_NE(s.restore(st), "");
}

}  // namespace
}  // namespace neatfx::iec
