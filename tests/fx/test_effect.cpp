// Settings (ranges, validation naming the field, clamping, names), the network layout of each
// class (the paper's inputs and outputs, plus the options), and random effects.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "fx/effect.h"
#include "fx/layout.h"
#include "fx/settings.h"
#include "fx/settings_schema.h"
#include "neat/markings.h"
#include "net/program.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::fx {
namespace {

using Names = std::vector<std::string>;

TEST(Settings, DefaultsAreValidForEveryClass) {
    for (int c = 0; c < kEffectClassCount; ++c)
        EXPECT_EQ(validate_settings(default_settings(static_cast<EffectClass>(c))), "");
}

TEST(Settings, DefaultsAreThePapersBehaviour) {
    const EffectSettings s = default_settings(EffectClass::Generic);
    EXPECT_FALSE(s.input_age || s.input_random || s.input_time || s.output_size || s.output_alpha);
    EXPECT_FALSE(s.beam_pin_ends);
    EXPECT_EQ(s.blend, BlendMode::Additive);
    EXPECT_GE(s.control_points, 4u);
    EXPECT_LE(s.control_points, 8u);
}

TEST(Settings, ValidationNamesTheField) {
    const EffectSettings d = default_settings(EffectClass::Generic);
    EffectSettings s = d;
    s.ttl_min = -1.0f;
    EXPECT_EQ(validate_settings(s).rfind("ttl_min:", 0), 0u) << validate_settings(s);
    s = d;
    s.ttl_min = 3.0f;
    s.ttl_max = 2.0f;
    EXPECT_EQ(validate_settings(s).rfind("ttl_max:", 0), 0u);
    s = d;
    s.shape_size.y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(validate_settings(s).rfind("shape_size.y:", 0), 0u);
    s = d;
    s.max_particles = 0;
    EXPECT_EQ(validate_settings(s).rfind("max_particles:", 0), 0u);
    s = d;
    s.control_points = 1;
    EXPECT_EQ(validate_settings(s).rfind("control_points:", 0), 0u);
    s = d;
    s.beam_target.z = 1e9f;
    EXPECT_EQ(validate_settings(s).rfind("beam_target.z:", 0), 0u);
    s = d;
    s.max_particles = 4000000;
    s.trail_length = 256;
    EXPECT_EQ(validate_settings(s).rfind("trail_length:", 0), 0u);
    s = d;
    s.emission_rate = std::numeric_limits<float>::infinity();
    EXPECT_EQ(validate_settings(s).rfind("emission_rate:", 0), 0u);
}

TEST(Settings, ClampPullsEverythingIntoRange) {
    EffectSettings s = default_settings(EffectClass::Generic);
    s.ttl_min = 5.0f;
    s.ttl_max = 1.0f;
    s.max_speed = -3.0f;
    s.speed_scale = std::numeric_limits<float>::quiet_NaN();
    s.max_particles = 0;
    s.control_points = 1000;
    s.trail_length = 256;
    s.shape_size.x = 1e9f;
    const EffectSettings c = clamp_settings(s);
    EXPECT_EQ(validate_settings(c), "");
    EXPECT_EQ(c.ttl_max, 5.0f);
    EXPECT_EQ(c.max_speed, 0.0f);
    EXPECT_EQ(c.speed_scale, default_settings(EffectClass::Generic).speed_scale);
    EXPECT_EQ(c.max_particles, 1u);
    EXPECT_EQ(c.control_points, 32u);
    EXPECT_EQ(c.shape_size.x, 1000.0f);
}

TEST(Settings, NamesRoundTrip) {
    std::set<std::string_view> seen;
    for (int i = 0; i < kEffectClassCount; ++i) {
        const auto c = static_cast<EffectClass>(i);
        EXPECT_EQ(class_from_name(class_name(c)), c);
        seen.insert(class_name(c));
    }
    for (int i = 0; i < kShapeCount; ++i) {
        const auto s = static_cast<Shape>(i);
        EXPECT_EQ(shape_from_name(shape_name(s)), s);
        seen.insert(shape_name(s));
    }
    for (int i = 0; i < kBlendModeCount; ++i) {
        const auto b = static_cast<BlendMode>(i);
        EXPECT_EQ(blend_from_name(blend_name(b)), b);
    }
    EXPECT_EQ(seen.size(), size_t(kEffectClassCount + kShapeCount));
    EXPECT_EQ(class_from_name("Generic"), std::nullopt);
    EXPECT_EQ(shape_from_name(""), std::nullopt);
    EXPECT_EQ(shape_name(Shape::SphereSurface), "sphere_surface");
}

TEST(Settings, EverySchemaRowIsCompleteAndItsDefaultsInRange) {
    std::set<std::string_view> keys;
    for (const SettingField& f : settings_schema()) {
        EXPECT_TRUE(keys.insert(f.key).second) << f.key << " twice";
        EXPECT_FALSE(f.label.empty()) << f.key;
        EXPECT_GT(f.tooltip.size(), 10u) << f.key;
        EXPECT_LE(f.lo, f.hi) << f.key;
        EXPECT_NE(f.classes, 0) << f.key;
        for (double d : f.defaults) EXPECT_TRUE(d >= f.lo && d <= f.hi) << f.key;
        if (f.gene.gene && f.type != FieldType::Flag) {
            EXPECT_LE(f.gene.reset_lo, f.gene.reset_hi) << f.key;
            EXPECT_GE(f.gene.reset_lo, f.lo) << f.key;
            EXPECT_LE(f.gene.reset_hi, f.hi) << f.key;
        }
    }
    EXPECT_GE(keys.size(), 30u);
}

TEST(Settings, TheSchemaDrivesValidationOfEveryNumericField) {
    // Each Count or Number field just above its range is refused, naming that field.
    for (const SettingField& f : settings_schema()) {
        if (f.type != FieldType::Count && f.type != FieldType::Number) continue;
        EffectSettings s = default_settings(EffectClass::Generic);
        set_field_value(s, f, f.hi + 1.0 + std::abs(f.hi) * 0.01);
        EXPECT_EQ(validate_settings(s).rfind(std::string(f.key) + ":", 0), 0u)
            << f.key << ": " << validate_settings(s);
        EXPECT_EQ(validate_settings(clamp_settings(s)), "") << f.key;
    }
}

TEST(Settings, ClassDefaultsComeFromTheSchema) {
    EXPECT_EQ(default_settings(EffectClass::Plane).max_particles, 500u);
    EXPECT_EQ(default_settings(EffectClass::Trail).emission_rate, 60.0f);
    EXPECT_EQ(default_settings(EffectClass::Generic).max_particles, 2000u);
    const SettingField* ttl = find_setting("ttl_min");
    ASSERT_NE(ttl, nullptr);
    EXPECT_EQ(ttl->unit, "s");
    EXPECT_EQ(find_setting("shape_size.y")->component, &Vec3::y);
    EXPECT_EQ(find_setting("nonsense"), nullptr);
}

TEST(Layout, EachClassHasThePapersInputsAndOutputs) {
    const EffectSettings s = default_settings(EffectClass::Generic);
    const NetworkLayout g = network_layout(EffectClass::Generic, s);
    EXPECT_EQ(g.input_names(), (Names{"Px", "Py", "Pz", "Dc"}));
    EXPECT_EQ(g.output_names(), (Names{"Vx", "Vy", "Vz", "R", "G", "B"}));
    const NetworkLayout t = network_layout(EffectClass::Trail, s);
    EXPECT_EQ(t.inputs, g.inputs);
    EXPECT_EQ(t.outputs, g.outputs);
    const NetworkLayout b = network_layout(EffectClass::Beam, s);
    EXPECT_EQ(b.input_names(), (Names{"Px", "Py", "Pz", "Dt"}));
    EXPECT_EQ(b.output_names(), (Names{"Vx", "Vy", "Vz", "R", "G", "B"}));
    const NetworkLayout p = network_layout(EffectClass::Plane, s);
    EXPECT_EQ(p.input_names(), (Names{"Px", "Pz", "Dc"}));
    EXPECT_EQ(p.output_names(), (Names{"Vx", "Vz", "R", "G", "B"}));
    const neat::MinimalLayout m = p.minimal();
    EXPECT_EQ(m.num_inputs(), 3);
    EXPECT_EQ(m.num_outputs(), 5);
    EXPECT_TRUE(m.bias);
    // Node ids come from the names: Px is the same node in every class.
    EXPECT_EQ(m.inputs[0], neat::io_node_id(neat::NodeKind::Input, "Px"));
    EXPECT_EQ(m.inputs[0], g.minimal().inputs[0]);
}

TEST(Layout, EveryPortHasAWordForADesigner) {
    for (int i = 0; i < kInputCount; ++i) {
        EXPECT_FALSE(input_info(static_cast<Input>(i)).label.empty());
        EXPECT_FALSE(input_info(static_cast<Input>(i)).help.empty());
    }
    for (int o = 0; o < kOutputCount; ++o) EXPECT_FALSE(output_info(static_cast<Output>(o)).label.empty());
    EXPECT_EQ(output_info(Output::Vy).label, "Up-velocity");
}

TEST(Layout, OptionsAppendExtrasInFixedOrder) {
    EffectSettings s = default_settings(EffectClass::Plane);
    s.input_age = s.input_random = s.input_time = true;
    s.output_size = s.output_alpha = true;
    const NetworkLayout l = network_layout(EffectClass::Plane, s);
    EXPECT_EQ(l.input_names(), (Names{"Px", "Pz", "Dc", "Age", "Rnd", "T"}));
    EXPECT_EQ(l.output_names(), (Names{"Vx", "Vz", "R", "G", "B", "Size", "A"}));
    EXPECT_TRUE(l.has(Input::Age) && l.has(Output::A));
    s.input_age = false;
    const NetworkLayout l2 = network_layout(EffectClass::Generic, s);
    EXPECT_EQ(l2.input_names(), (Names{"Px", "Py", "Pz", "Dc", "Rnd", "T"}));
    EXPECT_FALSE(l2.has(Input::Age));
}

TEST(Effect, AMinimalEffectFitsItsLayoutAndCompilesWithTheNames) {
    Rng rng(7);
    for (int c = 0; c < kEffectClassCount; ++c) {
        const auto cls = static_cast<EffectClass>(c);
        const Effect e = neatfx::fixtures::minimal_effect(cls, rng).get();
        EXPECT_EQ(check_effect(e), "");
        EXPECT_EQ(e.genome.output_activation, neat::Activation::Identity);
        EXPECT_EQ(e.genome.num_hidden(), 0);
        const NetworkLayout l = effect_layout(e);
        const net::Program p = net::compile(e.genome, l.io_names());
        EXPECT_EQ(p.input_names, l.input_names());
        EXPECT_EQ(p.output_names, l.output_names());
        EXPECT_EQ(e.genome.num_enabled_connections(), (e.genome.num_inputs() + 1) * e.genome.num_outputs());
    }
}

TEST(Effect, CheckRejectsAGenomeOfAnotherLayout) {
    Rng rng(3);
    Effect e = neatfx::fixtures::minimal_effect(EffectClass::Generic, rng).edit();
    e.cls = EffectClass::Plane;
    EXPECT_EQ(check_effect(e).rfind("genome:", 0), 0u) << check_effect(e);
    e = neatfx::fixtures::minimal_effect(EffectClass::Generic, rng).edit();
    e.settings.output_alpha = true;
    EXPECT_NE(check_effect(e).find("outputs"), std::string::npos) << check_effect(e);
    e = neatfx::fixtures::minimal_effect(EffectClass::Generic, rng).edit();
    e.settings.max_speed = -1.0f;
    EXPECT_EQ(check_effect(e).rfind("settings.max_speed:", 0), 0u) << check_effect(e);
}

}  // namespace
}  // namespace neatfx::fx
