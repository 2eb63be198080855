// Life over time (fx applies it, so read-back and every renderer see it): fade in and out, size
// over life, gravity, and nothing popping at the end of its life; beam curves; plane corner rise.
#include <gtest/gtest.h>

#include <cmath>

#include "fx/system.h"
#include "fx_test_util.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::fx {
namespace {

using testing::wired_effect;

EffectSettings lives(float fade_in, float fade_out, float size_start, float size_end) {
    EffectSettings s = default_settings(EffectClass::Generic);
    s.emission_rate = 200.0f;
    s.ttl_min = s.ttl_max = 1.0f;  // life fraction = age
    s.fade_in = fade_in;
    s.fade_out = fade_out;
    s.size_start = size_start;
    s.size_end = size_end;
    return s;
}

float smooth(float x) { return x * x * (3.0f - 2.0f * x); }

TEST(Life, OpacityFadesInAndOutAndSizeGoesFromStartToEnd) {
    const EffectSettings s = lives(0.2f, 0.4f, 0.5f, 2.0f);
    System sys(wired_effect(EffectClass::Generic, s, {}), 1);
    for (int i = 0; i < 90; ++i) sys.step_fixed();
    const ElementView v = sys.elements();
    ASSERT_GT(sys.count(), 50u);
    for (size_t i = 0; i < sys.count(); ++i) {
        // The curves used the age before this step's ageing.
        const float life = sys.ages()[i] - static_cast<float>(kFixedStep);
        float a = 1.0f;
        if (life < 0.2f) a *= smooth(life / 0.2f);
        if (life > 0.6f) a *= smooth((1.0f - life) / 0.4f);
        EXPECT_NEAR(v.alpha[i], a, 1e-4f) << "life " << life;
        EXPECT_NEAR(v.size[i], s.particle_size * (0.5f + 1.5f * life), 1e-4f);
    }
}

TEST(Life, NothingPopsAtTheEndOfItsLifeWithTheDefaults) {
    for (EffectClass cls : testing::kAllClasses) {
        Rng rng(3);
        System sys(neatfx::fixtures::minimal_effect(cls, rng), 3);
        int near_death = 0;
        for (int step = 0; step < 360; ++step) {
            sys.step_fixed();
            const ElementView v = sys.elements();
            for (size_t e = 0; e < v.alpha.size(); ++e) {
                const size_t o = e / sys.elements_per_owner();
                if (sys.ages()[o] > 0.97f * sys.ttls()[o]) {
                    ++near_death;
                    EXPECT_LT(v.alpha[e], 0.05f) << class_name(cls);
                }
            }
        }
        EXPECT_GT(near_death, 0) << class_name(cls);
    }
}

TEST(Life, NeutralCurvesLeaveTheColumnsAsTheNetworkSetThem) {
    const EffectSettings s = lives(0.0f, 0.0f, 1.0f, 1.0f);
    System sys(wired_effect(EffectClass::Generic, s, {}), 2);
    for (int i = 0; i < 30; ++i) sys.step_fixed();
    for (float a : sys.elements().alpha) EXPECT_EQ(a, 1.0f);
    for (float z : sys.elements().size) EXPECT_EQ(z, s.particle_size);
}

TEST(Life, GravityPullsDownMoreTheOlderAParticleIs) {
    EffectSettings s = lives(0.0f, 0.0f, 1.0f, 1.0f);
    s.gravity = 3.0f;
    s.shape = Shape::Point;
    s.emission_rate = 0.0f;
    s.burst_count = 10;
    s.ttl_min = s.ttl_max = 10.0f;
    // Up at a constant 1.5 * tanh(1) u/s from the network, then the fall: y(t) = v t - g t^2 / 2.
    System sys(wired_effect(EffectClass::Generic, s, {{"bias", "Vy", 1.0}}), 4);
    for (int i = 0; i < 120; ++i) sys.step_fixed();
    const float t = 2.0f, v = s.max_speed * std::tanh(1.0f) * s.speed_scale;
    for (size_t i = 0; i < sys.count(); ++i) EXPECT_NEAR(sys.elements().py[i], v * t - 0.5f * s.gravity * t * t, 0.06f);
    EXPECT_LT(sys.elements().vy[0], 0.0f);  // falling by now: a fountain
}

TEST(Life, BeamCurvesPassThroughOrNearTheirPoints) {
    EffectSettings s = default_settings(EffectClass::Beam);
    s.control_points = 7;
    s.shape = Shape::Sphere;
    s.shape_size = {1.0f, 1.0f, 1.0f};
    for (BeamCurve curve : {BeamCurve::Spline, BeamCurve::Polyline}) {
        s.beam_curve = curve;
        System sys(wired_effect(EffectClass::Beam, s, {}), 5);
        sys.step_fixed();
        for (size_t b = 0; b < sys.count(); ++b)
            for (size_t k = 0; k < 7; ++k) {  // through every control point, at t = k / 6
                const Vec3 p = sys.beam_point(b, static_cast<float>(k) / 6.0f), c = sys.control_point(b, k);
                EXPECT_NEAR(p.x, c.x, 1e-4f);
                EXPECT_NEAR(p.y, c.y, 1e-4f);
                EXPECT_NEAR(p.z, c.z, 1e-4f);
            }
        // Halfway between two points a polyline is on the segment.
        if (curve == BeamCurve::Polyline) {
            const Vec3 mid = sys.beam_point(0, 0.5f / 6.0f);
            const Vec3 want = (sys.control_point(0, 0) + sys.control_point(0, 1)) * 0.5f;
            EXPECT_NEAR(mid.y, want.y, 1e-4f);
        }
    }
    // The paper's Bezier curve does not pass through its inner points.
    s.beam_curve = BeamCurve::Bezier;
    System smooth(wired_effect(EffectClass::Beam, s, {}), 5);
    smooth.step_fixed();
    const Vec3 p = smooth.beam_point(0, 0.5f), c = smooth.control_point(0, 3);
    EXPECT_GT(std::abs(p.y - c.y) + std::abs(p.z - c.z), 1e-3f);
}

TEST(Life, ThePlaneRiseOutputLiftsEachCornerOnItsOwn) {
    EffectSettings s = default_settings(EffectClass::Plane);
    s.output_rise = true;
    const CheckedEffect e = wired_effect(EffectClass::Plane, s, {{"Px", "Vy", 2.0}});
    EXPECT_EQ(e->genome.num_outputs(), 6);  // Vx Vz R G B Vy
    System sys(e, 6);
    for (int i = 0; i < 60; ++i) sys.step_fixed();
    bool warped = false;
    for (size_t q = 0; q < sys.count(); ++q) warped = warped || sys.corner(q, 0).y != sys.corner(q, 2).y;
    EXPECT_TRUE(warped);
}

}  // namespace
}  // namespace neatfx::fx
