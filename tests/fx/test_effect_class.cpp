// The effect classes' descriptions and their dispatcher (fx/effect_class.h): every EffectClass
// value reaches its class file, each description says what the class is (elements per owner,
// geometry, emission, trails, layout), and a System of each class acts as its description says.
#include <gtest/gtest.h>

#include <stdexcept>

#include "fx/effect_class.h"
#include "fx/system.h"
#include "minimal_effect.h"

namespace neatfx::fx {
namespace {

System running(EffectClass cls, uint64_t seed) {
    Rng rng(seed);
    System sys(fixtures::minimal_effect(cls, rng), seed);
    for (int k = 0; k < 90; ++k) sys.step_fixed();
    return sys;
}

TEST(EffectClass, EveryValueReachesItsClassFile) {
    // A class added to the enum without its entries in the dispatcher fails here.
    ASSERT_EQ(kEffectClasses.size(), static_cast<size_t>(kEffectClassCount));
    for (int c = 0; c < kEffectClassCount; ++c) {
        const EffectClass cls = static_cast<EffectClass>(c);
        EXPECT_EQ(kEffectClasses[static_cast<size_t>(c)], cls);
        const ClassInfo& info = class_info(cls);
        EXPECT_EQ(info.cls, cls) << c;
        EXPECT_FALSE(info.name.empty()) << c;
        EXPECT_FALSE(info.help.empty()) << c;
        EXPECT_EQ(class_name(cls), info.name);
        EXPECT_EQ(class_from_name(info.name), cls) << info.name;
        EXPECT_GE(elements_per_owner(cls, default_settings(cls)), 1u) << info.name;
        EXPECT_GE(owner_capacity(cls, default_settings(cls)), 1u) << info.name;
        // The class's own step runs: a System of it steps and its lanes are its owners' elements.
        const System sys = running(cls, 7 + static_cast<uint64_t>(c));
        EXPECT_EQ(&sys.class_info(), &info);
        EXPECT_EQ(sys.elements_per_owner(), elements_per_owner(cls, sys.settings())) << info.name;
        EXPECT_EQ(sys.capacity(), owner_capacity(cls, sys.settings())) << info.name;
        EXPECT_GT(sys.count(), 0u) << info.name;
    }
}

TEST(EffectClass, AValueWithNoClassFileIsRefused) {
    const EffectClass none = static_cast<EffectClass>(kEffectClassCount);
    EXPECT_THROW(class_info(none), std::out_of_range);
    EXPECT_THROW(elements_per_owner(none, default_settings(EffectClass::Generic)), std::out_of_range);
    EXPECT_FALSE(class_from_name("smoke").has_value());
}

TEST(EffectClass, DescriptionsSayWhatEachClassIs) {
    const ClassInfo& g = class_info(EffectClass::Generic);
    EXPECT_EQ(g.geometry, Geometry::Particles);
    EXPECT_TRUE(g.emits && !g.trails && !g.planar);
    EXPECT_EQ(g.distance, Input::Dc);
    EXPECT_TRUE(g.engine_refusal.empty());

    const ClassInfo& b = class_info(EffectClass::Beam);
    EXPECT_EQ(b.geometry, Geometry::Curves);
    EXPECT_TRUE(!b.emits && !b.trails && !b.planar);
    EXPECT_EQ(b.distance, Input::Dt);
    EXPECT_FALSE(b.engine_refusal.empty());

    const ClassInfo& p = class_info(EffectClass::Plane);
    EXPECT_EQ(p.geometry, Geometry::Quads);
    EXPECT_TRUE(p.emits && !p.trails && p.planar);
    EXPECT_FALSE(p.engine_refusal.empty());
    EXPECT_EQ(p.distance, Input::Dc);

    const ClassInfo& t = class_info(EffectClass::Trail);
    EXPECT_EQ(t.geometry, Geometry::Particles);
    EXPECT_TRUE(t.emits && t.trails && !t.planar);
    EXPECT_TRUE(t.engine_heads && !t.engine_refusal.empty());
}

TEST(EffectClass, ElementsAndOwnersFollowTheSettings) {
    EffectSettings s = default_settings(EffectClass::Beam);
    s.control_points = 5;
    s.beams_per_system = 3;
    s.max_particles = 200;
    EXPECT_EQ(elements_per_owner(EffectClass::Beam, s), 5u);
    EXPECT_EQ(owner_capacity(EffectClass::Beam, s), 3u);
    EXPECT_EQ(elements_per_owner(EffectClass::Plane, s), 4u);
    EXPECT_EQ(elements_per_owner(EffectClass::Generic, s), 1u);
    EXPECT_EQ(elements_per_owner(EffectClass::Trail, s), 1u);
    EXPECT_EQ(owner_capacity(EffectClass::Plane, s), 200u);
    // Only a class that does not emit has a fixed owner count to set.
    set_fixed_owners(EffectClass::Beam, s, 2);
    EXPECT_EQ(s.beams_per_system, 2u);
    set_fixed_owners(EffectClass::Generic, s, 9);
    EXPECT_EQ(s.beams_per_system, 2u);
    EXPECT_EQ(s.max_particles, 200u);
}

TEST(EffectClass, TheLayoutFollowsTheDescription) {
    for (const EffectClass cls : kEffectClasses) {
        const ClassInfo& info = class_info(cls);
        EffectSettings s = default_settings(cls);
        s.output_rise = true;
        const NetworkLayout l = network_layout(cls, s);
        EXPECT_TRUE(l.has(info.distance)) << info.name;
        EXPECT_EQ(l.has(Input::Py), !info.planar) << info.name;
        EXPECT_EQ(l.has(Output::Vy), true) << info.name;  // planar: the rise output
        s.output_rise = false;
        EXPECT_EQ(network_layout(cls, s).has(Output::Vy), !info.planar) << info.name;
    }
}

TEST(EffectClass, TrailPointsOnlyWhereTheClassTrails) {
    for (const EffectClass cls : kEffectClasses) {
        const System sys = running(cls, 3);
        size_t points = 0;
        for (size_t o = 0; o < sys.count(); ++o) points += sys.trail_count(o);
        EXPECT_EQ(points > 0, class_info(cls).trails) << class_name(cls);
    }
}

TEST(EffectClass, ViewCentreIsTheBeamsMidpointElseTheOrigin) {
    EffectSettings s = default_settings(EffectClass::Beam);
    s.beam_target = {2.0f, 4.0f, -6.0f};
    const Vec3 c = view_centre(EffectClass::Beam, s);
    EXPECT_FLOAT_EQ(c.x, 1.0f);
    EXPECT_FLOAT_EQ(c.y, 2.0f);
    EXPECT_FLOAT_EQ(c.z, -3.0f);
    for (const EffectClass cls : {EffectClass::Generic, EffectClass::Plane, EffectClass::Trail}) {
        const Vec3 o = view_centre(cls, s);
        EXPECT_EQ(o.x, 0.0f);
        EXPECT_EQ(o.y, 0.0f);
        EXPECT_EQ(o.z, 0.0f);
    }
}

}  // namespace
}  // namespace neatfx::fx
