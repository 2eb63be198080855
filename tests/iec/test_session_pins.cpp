// Pins in the session (iec/session.h, Generation::pins): a gene set by hand in an edit is pinned,
// every way the session breeds keeps it, a reset of the class keeps it and one of another class
// drops it, unpin, clear and undo / redo move the pins with the generations, and the session file
// keeps them (format 5; stored format-3 and format-4 files load with none).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "evo/breed.h"
#include "fx/settings_schema.h"
#include "iec/session.h"
#include "iec/session_file.h"
#include "io/effect_file.h"
#include "session_test_util.h"

namespace neatfx::iec {
namespace {

using nlohmann::json;

const fx::SettingField* const kFrame[] = {fx::find_setting("velocity_frame")};

/// The first slot whose frame is not the cylinder (-1: none).
int not_cylinder(const Session& s) {
    for (int k = 0; k < kCandidates; ++k)
        if (s.candidate(k).effect->settings.velocity_frame != fx::VelocityFrame::Cylinder) return k;
    return -1;
}

/// Selects the first candidate that is not a cylinder and gives it the cylinder frame, edited in
/// and pinned as the panel does. Its slot, or -1 when that failed.
int pin_cylinder(Session& s) {
    const int slot = not_cylinder(s);
    if (slot < 0 || !s.select(slot).empty()) return -1;
    fx::EffectSettings v = s.candidate(slot).effect->settings;
    v.velocity_frame = fx::VelocityFrame::Cylinder;
    const int slots[] = {slot};
    return s.edit_candidates(slots, std::span(&v, 1), "Motion frame of " + std::to_string(slot + 1), kFrame).empty() ? slot : -1;
}

void expect_all_cylinder(const Session& s, const std::string& after) {
    for (int k = 0; k < kCandidates; ++k)
        EXPECT_EQ(s.candidate(k).effect->settings.velocity_frame, fx::VelocityFrame::Cylinder)
            << "candidate " << k << " after " << after;
}

const evo::Pin kCylinderPin{fx::find_setting("velocity_frame"), static_cast<double>(fx::VelocityFrame::Cylinder)};

TEST(SessionPins, AnEditPinsAndEveryWayOfBreedingKeepsThePin) {
    Session s(31, fx::EffectClass::Generic);
    const int slot = pin_cylinder(s);
    ASSERT_GE(slot, 0);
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
    // Evolve toward another effect of the class (the search): every candidate it hands back.
    const int before = s.generation_count();
    const evo::EffectAsset target = s.candidate(3);
    ASSERT_EQ(s.evolve_toward(target, 200, 0.0, "three"), "");
    ASSERT_EQ(s.generation_count(), before + 1);
    for (const auto& c : s.generation(before).candidates)
        EXPECT_EQ(c.effect->settings.velocity_frame, fx::VelocityFrame::Cylinder) << "evolve toward";
    EXPECT_EQ(s.generation(before).pins.size(), 1u);
    EXPECT_EQ(s.pins().size(), 1u);
}

TEST(SessionPins, AResetKeepsThePinsOfItsClassAndAnotherClassDropsThem) {
    Session s(32, fx::EffectClass::Generic);
    ASSERT_GE(pin_cylinder(s), 0);
    ASSERT_EQ(s.reset(), "");
    expect_all_cylinder(s, "R");
    EXPECT_EQ(s.pins().size(), 1u);
    ASSERT_EQ(s.reset_as(fx::EffectClass::Beam), "");
    EXPECT_TRUE(s.pins().empty()) << "a reset in another class starts over";
    ASSERT_EQ(s.undo(), "");
    EXPECT_EQ(s.pins().size(), 1u) << "one undo brings back the class and its pins";
    EXPECT_EQ(s.cls(), fx::EffectClass::Generic);
}

TEST(SessionPins, UnpinAndClearAreUndoStepsAndTheSessionFileKeepsThePins) {
    Session s(33, fx::EffectClass::Generic);
    ASSERT_GE(pin_cylinder(s), 0);
    ASSERT_EQ(s.new_generation(), "");
    expect_all_cylinder(s, "N");
    const int bred = s.current();
    EXPECT_EQ(s.unpin("shape"), "") << "not pinned: nothing to do";
    EXPECT_EQ(s.current(), bred);
    ASSERT_EQ(s.unpin("velocity_frame"), "");
    EXPECT_TRUE(s.pins().empty());
    EXPECT_EQ(s.label(s.current()), "Gen " + std::to_string(s.history_list()[static_cast<size_t>(bred)].number) +
                                        ", edit 1: unpinned Motion frame");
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
    // The pins are in the session file, per generation, as the effect file writes their rows.
    const std::string text = session_to_text(s);
    const json j = json::parse(text);
    EXPECT_EQ(j["generations"][bred]["pins"], json::parse(R"([{"key": "velocity_frame", "value": "cylinder"}])"));
    EXPECT_EQ(j["generations"][cleared]["pins"], json::array());
    const Session back = session_from_text(text);
    EXPECT_EQ(back.generation(bred).pins, s.generation(bred).pins);
    EXPECT_TRUE(back.generation(cleared).pins.empty());
    EXPECT_EQ(session_to_text(back), text);
}

TEST(SessionPins, EveryKindOfPinAndTheOutputActivationRateRoundTrip) {
    Session s(35, fx::EffectClass::Plane);
    fx::EffectSettings v = s.candidate(1).effect->settings;
    v.shape = fx::Shape::Ring;
    v.input_time = !v.input_time;
    v.speed_scale = 1.75f;
    v.emission_rate = 42.5f;
    v.output_rise = true;
    std::vector<const fx::SettingField*> rows;
    for (const char* key : {"shape", "input_time", "speed_scale", "emission_rate", "output_rise"})
        rows.push_back(fx::find_setting(key));
    const int slots[] = {1};
    ASSERT_EQ(s.edit_candidates(slots, std::span(&v, 1), "five", rows), "");
    ASSERT_EQ(s.pins().size(), 7u) << "the emission pattern's three rows";
    EvolutionSettings e = s.evolution();
    e.mutation.output_activation_prob = 0.125;
    ASSERT_EQ(s.set_evolution(e), "");
    const std::string text = session_to_text(s);
    EXPECT_EQ(json::parse(text)["evolution"]["output_activation_prob"], 0.125);
    const Session back = session_from_text(text);
    EXPECT_EQ(back.generation(1).pins, s.generation(1).pins);
    EXPECT_EQ(back.evolution().mutation.output_activation_prob, 0.125);
    EXPECT_EQ(session_to_text(back), text);
}

TEST(SessionPins, OlderSessionsLoadWithNoPinsAndTheDefaultOutputActivationRate) {
    // Stored by the builds before pins (format 3, and format 4 with rejections): no "pins" in a
    // generation, and the evolution settings without output_activation_prob (those sessions
    // bred with the default).
    for (const auto& [folder, version] : {std::pair<const char*, int>{"v3", 3}, {"v4", 4}}) {
        const std::filesystem::path dir = std::filesystem::path(NEATFX_SOURCE_DIR) / "tests/iec/data" / folder;
        int files = 0;
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            if (entry.path().extension() != ".session") continue;
            ++files;
            SCOPED_TRACE(entry.path().string());
            const json old = json::parse(testing::read_text(entry.path()));
            ASSERT_EQ(old["format"]["version"], version);
            ASSERT_FALSE(old["evolution"].contains("output_activation_prob"));
            const Session s = load_session(entry.path());
            ASSERT_EQ(s.generation_count(), static_cast<int>(old["generations"].size()));
            for (int g = 0; g < s.generation_count(); ++g) EXPECT_TRUE(s.generation(g).pins.empty()) << g;
            EXPECT_EQ(s.evolution().mutation.output_activation_prob, evo::kOutputActivationRate);
            const json now = json::parse(session_to_text(s));
            EXPECT_EQ(now["format"]["version"], kSessionFormatVersion);
            for (auto it = old["evolution"].begin(); it != old["evolution"].end(); ++it)
                EXPECT_EQ(now["evolution"][it.key()], it.value()) << it.key();
            EXPECT_EQ(now["evolution"]["output_activation_prob"], evo::kOutputActivationRate);
            for (size_t g = 0; g < old["generations"].size(); ++g) {  // the tree and its effects as they were
                const json &a = old["generations"][g], &b = now["generations"][g];
                for (const char* k : {"parent", "origin", "selection", "bred_from", "source"})
                    EXPECT_EQ(b[k], a[k]) << g << k;
                for (size_t c = 0; c < a["candidates"].size(); ++c)  // as the effect format migrates them
                    EXPECT_EQ(b["candidates"][c], io::effect_to_json(io::effect_from_json(a["candidates"][c]))) << g << " " << c;
                if (version >= 4) EXPECT_EQ(b["rejected"], a["rejected"]) << g;
                EXPECT_EQ(b["pins"], json::array());
            }
            for (const char* k : {"current", "undo", "redo", "rng", "class", "favourites"})
                EXPECT_EQ(now[k], old[k]) << k;
            for (auto it = old["settings"].begin(); it != old["settings"].end(); ++it)  // newer settings added
                EXPECT_EQ(now["settings"][it.key()], it.value()) << it.key();
            json with_pins = old;
            with_pins["generations"][0]["pins"] = json::array();
            EXPECT_THROW((void)session_from_json(with_pins), SessionFileError) << "older formats had no pins";
            json with_rate = old;
            with_rate["evolution"]["output_activation_prob"] = 0.05;
            EXPECT_THROW((void)session_from_json(with_rate), SessionFileError) << "older formats did not save the rate";
        }
        EXPECT_GE(files, 1) << folder;
    }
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
