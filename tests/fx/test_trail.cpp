// The trail class: generic particles (the same network) that drop a trail point every
// trail_interval into a per-particle ring buffer of trail_length points; trail points keep the
// colour they were dropped with and shrink and fade over their life.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fx_test_util.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::fx {
namespace {

EffectSettings trail_settings() {
    EffectSettings s = default_settings(EffectClass::Generic);
    s.max_particles = 50;
    s.emission_rate = 0.0f;
    s.burst_count = 20;
    s.ttl_min = s.ttl_max = 100.0f;
    s.trail_length = 10;
    s.trail_interval = 0.05f;  // every 3 internal steps
    s.trail_size = 0.5f;
    s.shape = Shape::Sphere;
    s.fade_in = s.fade_out = 0.0f;  // no life curves: the columns are the network's alone
    s.size_start = s.size_end = 1.0f;
    return s;
}

TEST(Trail, UsesTheGenericNetworkLayout) {
    Rng rng(1);
    CheckedEffect e = neatfx::fixtures::minimal_effect(EffectClass::Trail, rng);
    e = testing::with_settings(e, trail_settings());
    const System sys(e, 1);
    EXPECT_EQ(sys.program().input_names, (std::vector<std::string>{"Px", "Py", "Pz", "Dc"}));
    EXPECT_EQ(sys.program().output_names,
              (std::vector<std::string>{"Vx", "Vy", "Vz", "R", "G", "B"}));
}

TEST(Trail, PointsKeepTheColourAndPositionTheyWereDroppedWith) {
    CheckedEffect e = testing::evolved_effect(EffectClass::Trail, neat::Activation::Sine, 2);
    EffectSettings s = trail_settings();
    s.input_time = false;
    e = testing::with_settings(e, s);
    System sys(e, 2);
    struct Drop { float x, r, g, b; uint64_t step; };
    std::vector<Drop> drops;  // particle 0's drops, oldest first
    size_t last_count = 0;
    for (int step = 0; step < 90; ++step) {
        sys.step_fixed();
        const size_t n = sys.trail_count(0);
        const TrailPoint newest = n ? sys.trail_point(0, 0) : TrailPoint{};
        if (n > 0 && newest.age == 0.0f) {  // dropped this step: the particle's state now
            const ElementView v = sys.elements();
            EXPECT_EQ(newest.position.x, v.px[0]);
            EXPECT_EQ(newest.r, v.r[0]);
            EXPECT_EQ(newest.g, v.g[0]);
            EXPECT_EQ(newest.b, v.b[0]);
            drops.push_back({v.px[0], v.r[0], v.g[0], v.b[0], sys.steps()});
        }
        EXPECT_LE(n, 10u);
        EXPECT_GE(n + 1, last_count);
        last_count = n;
        // Older points still hold their own colours.
        for (size_t k = 0; k < n; ++k) {
            const Drop& d = drops[drops.size() - 1 - k];
            const TrailPoint p = sys.trail_point(0, k);
            EXPECT_EQ(p.r, d.r);
            EXPECT_EQ(p.g, d.g);
            EXPECT_EQ(p.position.x, d.x);
            EXPECT_NEAR(p.age, (sys.steps() - d.step) * kFixedStep, 1e-5);
        }
    }
    EXPECT_EQ(drops.size(), 30u);  // 1.5 s at one drop per 0.05 s
    EXPECT_EQ(sys.trail_count(0), 10u);
}

TEST(Trail, PointsShrinkAndFadeOverTheirLife) {
    Rng rng(3);
    CheckedEffect e = neatfx::fixtures::minimal_effect(EffectClass::Trail, rng);
    e = testing::with_settings(e, trail_settings());
    System sys(e, 3);
    for (int i = 0; i < 200; ++i) sys.step_fixed();
    const float life = sys.trail_life();
    EXPECT_FLOAT_EQ(life, 10 * 0.05f);
    for (size_t p = 0; p < sys.count(); ++p) {
        float last_size = 1e9f, last_alpha = 2.0f;
        for (size_t k = 0; k < sys.trail_count(p); ++k) {
            const TrailPoint t = sys.trail_point(p, k);
            EXPECT_LT(t.age, life);
            const float left = 1.0f - t.age / life;
            EXPECT_NEAR(t.size, e->settings.particle_size * e->settings.trail_size * left, 1e-6f);
            EXPECT_NEAR(t.alpha, left, 1e-6f);
            EXPECT_LT(t.size, last_size);
            EXPECT_LT(t.alpha, last_alpha);
            last_size = t.size;
            last_alpha = t.alpha;
        }
    }
}

TEST(Trail, TrailsFollowTheirParticleThroughCompaction) {
    EffectSettings s = trail_settings();
    s.emission_rate = 40.0f;
    s.ttl_min = 0.3f;
    s.ttl_max = 1.5f;
    CheckedEffect e = testing::evolved_effect(EffectClass::Trail, neat::Activation::Tanh, 4);
    e = testing::with_settings(e, s);
    System sys(e, 4);
    for (int step = 0; step < 600; ++step) {
        sys.step_fixed();
        // The newest point of each particle lies within one drop interval of its path: at most
        // S * max_speed * interval away, and its ages fit the particle's age.
        const ElementView v = sys.elements();
        for (size_t p = 0; p < sys.count(); ++p) {
            if (sys.trail_count(p) == 0) continue;
            const TrailPoint t = sys.trail_point(p, 0);
            const float d = length(t.position - Vec3{v.px[p], v.py[p], v.pz[p]});
            ASSERT_LE(d, s.speed_scale * s.max_speed * (s.trail_interval + kFixedStep) + 1e-4f);
            ASSERT_LE(t.age, sys.ages()[p] + 1e-5f);
        }
    }
    EXPECT_TRUE(testing::all_finite(sys));
}

}  // namespace
}  // namespace neatfx::fx
