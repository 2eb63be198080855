// The beam class: beams_per_system beams of control_points Bezier control points each, born
// along the line from the system to the target (jittered by the generation shape), moved by
// the network from Px Py Pz and Dt (distance to the target); beams respawn by their ttl.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fx_test_util.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::fx {
namespace {

using testing::wired_effect;

constexpr float kTol = 2e-5f;

EffectSettings beam_settings() {
    EffectSettings s = default_settings(EffectClass::Generic);
    s.beams_per_system = 5;
    s.control_points = 7;
    s.beam_target = {4.0f, 1.0f, -2.0f};
    s.shape = Shape::Point;
    s.ttl_min = s.ttl_max = 100.0f;
    s.max_speed = 3.0f;
    s.speed_scale = 0.5f;
    return s;
}

float colour(float o) { return (std::tanh(o) + 1.0f) * 0.5f; }

TEST(Beam, ControlPointsAreBornEvenlyAlongTheLineToTheTarget) {
    const EffectSettings s = beam_settings();
    const System sys(wired_effect(EffectClass::Beam, s, {}), 1, {3.0f, 3.0f, 3.0f});
    ASSERT_EQ(sys.count(), 5u);
    EXPECT_EQ(sys.elements_per_owner(), 7u);
    EXPECT_EQ(sys.element_count(), 35u);
    for (size_t b = 0; b < sys.count(); ++b)
        for (size_t k = 0; k < 7; ++k) {
            const Vec3 p = sys.control_point(b, k), want = s.beam_target * (k / 6.0f);
            EXPECT_NEAR(p.x, want.x, 1e-6f);
            EXPECT_NEAR(p.y, want.y, 1e-6f);
            EXPECT_NEAR(p.z, want.z, 1e-6f);
        }
}

TEST(Beam, ControlPointsAreJitteredByTheGenerationShape) {
    EffectSettings s = beam_settings();
    s.shape = Shape::Sphere;
    s.shape_size = {0.25f, 0.25f, 0.25f};
    const System sys(wired_effect(EffectClass::Beam, s, {}), 2);
    float most = 0.0f;
    for (size_t b = 0; b < sys.count(); ++b)
        for (size_t k = 0; k < 7; ++k) {
            const float d = length(sys.control_point(b, k) - s.beam_target * (k / 6.0f));
            EXPECT_LE(d, 0.25f + 1e-5f);
            most = std::max(most, d);
        }
    EXPECT_GT(most, 0.1f);
}

TEST(Beam, NetworkReadsPositionsAndDistanceToTarget) {
    EffectSettings s = beam_settings();
    s.shape = Shape::Box;
    const CheckedEffect e = wired_effect(EffectClass::Beam, s,
                                  {{"Px", "Vx", 1.0}, {"Py", "Vy", -1.0}, {"Pz", "Vz", 0.5},
                                   {"Dt", "R", 1.0}, {"Dt", "G", -0.3}, {"bias", "B", 1.0}});
    System sys(e, 3);
    EXPECT_EQ(sys.program().input_names, (std::vector<std::string>{"Px", "Py", "Pz", "Dt"}));
    sys.step_fixed();
    const ElementView b = sys.elements();
    const std::vector<float> x(b.px.begin(), b.px.end()), y(b.py.begin(), b.py.end()),
        z(b.pz.begin(), b.pz.end());
    sys.step_fixed();
    const ElementView v = sys.elements();
    const float st = static_cast<float>(0.5 * kFixedStep);
    const Vec3 t = s.beam_target;
    for (size_t i = 0; i < sys.element_count(); ++i) {
        const float vx = 3.0f * std::tanh(x[i]), vy = 3.0f * std::tanh(-y[i]),
                    vz = 3.0f * std::tanh(0.5f * z[i]);
        const float dt = length(Vec3{x[i], y[i], z[i]} - t);
        EXPECT_NEAR(v.vx[i], vx, kTol);
        EXPECT_NEAR(v.vy[i], vy, kTol);
        EXPECT_NEAR(v.vz[i], vz, kTol);
        EXPECT_NEAR(v.px[i], x[i] + st * vx, kTol);
        EXPECT_NEAR(v.py[i], y[i] + st * vy, kTol);
        EXPECT_NEAR(v.pz[i], z[i] + st * vz, kTol);
        EXPECT_NEAR(v.r[i], colour(dt), kTol);
        EXPECT_NEAR(v.g[i], colour(-0.3f * dt), kTol);
        EXPECT_NEAR(v.b[i], colour(1.0f), kTol);
    }
}

TEST(Beam, BezierCurveStartsAndEndsAtItsEndControlPoints) {
    const std::vector<Vec3> cp = {{0, 0, 0}, {1, 2, 0}, {2, 0, 0}};
    const Vec3 mid = bezier_point(cp, 0.5f);  // (1-t)^2 P0 + 2t(1-t) P1 + t^2 P2
    EXPECT_FLOAT_EQ(mid.x, 1.0f);
    EXPECT_FLOAT_EQ(mid.y, 1.0f);
    EXPECT_EQ(bezier_point(cp, 0.0f), cp[0]);
    EXPECT_EQ(bezier_point(cp, 1.0f), cp[2]);
    EXPECT_EQ(bezier_point({}, 0.3f), Vec3{});

    EffectSettings s = beam_settings();
    s.shape = Shape::Box;
    Rng rng(4);
    CheckedEffect e = neatfx::fixtures::minimal_effect(EffectClass::Beam, rng);
    e = testing::with_settings(e, s);
    System sys(e, 4);
    for (int i = 0; i < 20; ++i) sys.step_fixed();
    for (size_t b = 0; b < sys.count(); ++b) {
        EXPECT_EQ(sys.beam_point(b, 0.0f), sys.control_point(b, 0));
        const Vec3 end = sys.beam_point(b, 1.0f), last = sys.control_point(b, 6);
        EXPECT_NEAR(end.x, last.x, 1e-5f);
        EXPECT_NEAR(end.y, last.y, 1e-5f);
        EXPECT_NEAR(end.z, last.z, 1e-5f);
    }
}

TEST(Beam, BeamsRespawnByTheirTimeToLive) {
    EffectSettings s = beam_settings();
    s.ttl_min = 0.2f;
    s.ttl_max = 0.5f;
    Rng rng(5);
    CheckedEffect e = neatfx::fixtures::minimal_effect(EffectClass::Beam, rng, neat::Activation::Sine);
    e = testing::with_settings(e, s);
    System sys(e, 5);
    std::vector<int> reborn(s.beams_per_system, 0);
    std::vector<float> last_age(s.beams_per_system, 0.0f);
    for (int step = 0; step < 120; ++step) {
        sys.step_fixed();
        ASSERT_EQ(sys.count(), s.beams_per_system);
        for (size_t b = 0; b < sys.count(); ++b) {
            EXPECT_LT(sys.ages()[b], sys.ttls()[b]);
            EXPECT_GE(sys.ttls()[b], s.ttl_min);
            EXPECT_LE(sys.ttls()[b], s.ttl_max);
            if (sys.ages()[b] < last_age[b]) {
                ++reborn[b];
                // A reborn beam starts on the line again (Point shape: exactly).
                EXPECT_NEAR(sys.control_point(b, 3).x, s.beam_target.x * 0.5f, 1e-6f);
            }
            last_age[b] = sys.ages()[b];
        }
    }
    for (int r : reborn) EXPECT_GE(r, 3);  // 2 s with lives of at most 0.5 s
}

TEST(Beam, PinnedEndsStayAtSystemAndTarget) {
    EffectSettings s = beam_settings();
    s.beam_pin_ends = true;
    s.shape = Shape::Sphere;
    Rng rng(6);
    CheckedEffect e = neatfx::fixtures::minimal_effect(EffectClass::Beam, rng);
    e = testing::with_settings(e, s);
    System sys(e, 6);
    for (int i = 0; i < 100; ++i) sys.step_fixed();
    for (size_t b = 0; b < sys.count(); ++b) {
        EXPECT_EQ(sys.control_point(b, 0), Vec3{});
        EXPECT_EQ(sys.control_point(b, 6), s.beam_target);
        EXPECT_NE(sys.control_point(b, 3), s.beam_target * 0.5f);
    }
}

}  // namespace
}  // namespace neatfx::fx
