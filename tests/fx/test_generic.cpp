// The generic class: the network reads exactly Px Py Pz (relative to the system) and Dc, and its
// outputs become velocity = max_speed * tanh(o), colour = (tanh(o) + 1) / 2, with
// P_t = P_{t-1} + S*V*T. Hand-wired genomes echo inputs to outputs so each value can be computed
// by hand. Also the extra inputs and outputs of the options, and the read-back.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fx/shapes.h"
#include "fx_test_util.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::fx {
namespace {

using testing::wired_effect;

constexpr float kTol = 2e-5f;  // net/'s tanh is within ~1e-6 of libm's

EffectSettings echo_settings() {
    EffectSettings s = default_settings(EffectClass::Generic);
    s.max_particles = 300;
    s.emission_rate = 0.0f;
    s.burst_count = 200;
    s.ttl_min = s.ttl_max = 100.0f;
    s.shape = Shape::Box;
    s.shape_size = {1.5f, 1.0f, 0.5f};
    s.max_speed = 2.0f;
    s.speed_scale = 1.5f;
    s.fade_in = s.fade_out = 0.0f;  // no life curves: the columns are the network's alone
    s.size_start = s.size_end = 1.0f;
    return s;
}

struct Snapshot {
    std::vector<float> px, py, pz, rnd, age, ttl;
    explicit Snapshot(const System& s) {
        const ElementView v = s.elements();
        px.assign(v.px.begin(), v.px.end());
        py.assign(v.py.begin(), v.py.end());
        pz.assign(v.pz.begin(), v.pz.end());
        rnd.assign(v.random.begin(), v.random.end());
        age.assign(s.ages().begin(), s.ages().end());
        ttl.assign(s.ttls().begin(), s.ttls().end());
    }
};

float colour(float o) { return (std::tanh(o) + 1.0f) * 0.5f; }

TEST(Generic, NetworkReadsPositionsAndDistanceToCentre) {
    const EffectSettings s = echo_settings();
    const CheckedEffect e = wired_effect(EffectClass::Generic, s,
                                  {{"Px", "Vx", 1.0}, {"Py", "Vy", 1.0}, {"Pz", "Vz", 1.0},
                                   {"Dc", "R", 1.0}, {"bias", "G", 0.5}, {"Px", "B", -2.0}});
    // The system sits away from the origin: the network sees positions relative to it.
    System sys(e, 1, {10.0f, -4.0f, 3.0f});
    EXPECT_EQ(sys.program().input_names, (std::vector<std::string>{"Px", "Py", "Pz", "Dc"}));
    sys.step_fixed();
    ASSERT_EQ(sys.count(), 200u);
    const Snapshot before(sys);
    sys.step_fixed();
    ASSERT_EQ(sys.count(), 200u);
    const ElementView v = sys.elements();
    const float st = static_cast<float>(1.5 * kFixedStep);
    for (size_t i = 0; i < sys.count(); ++i) {
        const float x = before.px[i], y = before.py[i], z = before.pz[i];
        ASSERT_TRUE(shape_contains(Shape::Box, s.shape_size, {x, y, z}, 0.2f));
        const float vx = 2.0f * std::tanh(x), vy = 2.0f * std::tanh(y), vz = 2.0f * std::tanh(z);
        EXPECT_NEAR(v.vx[i], vx, kTol);
        EXPECT_NEAR(v.vy[i], vy, kTol);
        EXPECT_NEAR(v.vz[i], vz, kTol);
        EXPECT_NEAR(v.px[i], x + st * vx, kTol);
        EXPECT_NEAR(v.py[i], y + st * vy, kTol);
        EXPECT_NEAR(v.pz[i], z + st * vz, kTol);
        EXPECT_NEAR(v.r[i], colour(std::sqrt(x * x + y * y + z * z)), kTol);
        EXPECT_NEAR(v.g[i], colour(0.5f), kTol);
        EXPECT_NEAR(v.b[i], colour(-2.0f * x), kTol);
        EXPECT_EQ(v.size[i], s.particle_size);
        EXPECT_EQ(v.alpha[i], 1.0f);
    }
}

TEST(Generic, VelocityAndColourAreBounded) {
    EffectSettings s = echo_settings();
    const CheckedEffect e = wired_effect(EffectClass::Generic, s,
                                  {{"bias", "Vx", 1e6}, {"bias", "Vy", -1e6}, {"bias", "R", 1e6},
                                   {"bias", "G", -1e6}});
    System sys(e, 2);
    for (int i = 0; i < 10; ++i) sys.step_fixed();
    const ElementView v = sys.elements();
    for (size_t i = 0; i < sys.count(); ++i) {
        EXPECT_FLOAT_EQ(v.vx[i], s.max_speed);
        EXPECT_FLOAT_EQ(v.vy[i], -s.max_speed);
        EXPECT_EQ(v.vz[i], 0.0f);
        EXPECT_FLOAT_EQ(v.r[i], 1.0f);
        EXPECT_FLOAT_EQ(v.g[i], 0.0f);
        EXPECT_FLOAT_EQ(v.b[i], 0.5f);
    }
}

TEST(Generic, OptionInputsAreAgeFractionRandomConstantAndTime) {
    EffectSettings s = echo_settings();
    s.ttl_min = 1.0f;
    s.ttl_max = 3.0f;
    s.input_age = s.input_random = s.input_time = true;
    const CheckedEffect e = wired_effect(EffectClass::Generic, s,
                                  {{"Age", "R", 1.0}, {"Rnd", "G", 1.0}, {"T", "B", 1.0}});
    System sys(e, 3);
    for (int i = 0; i < 30; ++i) sys.step_fixed();
    const Snapshot before(sys);
    const float t = time_input(s, sys.time());  // the loop phase (tests/fx/test_time.cpp)
    ASSERT_GT(std::abs(t - static_cast<float>(sys.time())), 0.1f);  // not the seconds
    sys.step_fixed();
    const ElementView v = sys.elements();
    for (size_t i = 0; i < sys.count(); ++i) {
        EXPECT_GE(before.rnd[i], -1.0f);
        EXPECT_LE(before.rnd[i], 1.0f);
        EXPECT_EQ(v.random[i], before.rnd[i]);  // a constant
        EXPECT_NEAR(v.r[i], colour(before.age[i] / before.ttl[i]), kTol);
        EXPECT_NEAR(v.g[i], colour(before.rnd[i]), kTol);
        EXPECT_NEAR(v.b[i], colour(t), kTol);
    }
}

TEST(Generic, OptionOutputsDriveSizeAndAlpha) {
    EffectSettings s = echo_settings();
    s.output_size = s.output_alpha = true;
    const CheckedEffect e = wired_effect(EffectClass::Generic, s, {{"Px", "Size", 1.0}, {"Py", "A", 1.0}});
    System sys(e, 4);
    sys.step_fixed();
    const Snapshot before(sys);
    sys.step_fixed();
    const ElementView v = sys.elements();
    for (size_t i = 0; i < sys.count(); ++i) {
        EXPECT_NEAR(v.size[i], s.particle_size * (1.0f + std::tanh(before.px[i])), kTol);
        EXPECT_NEAR(v.alpha[i], colour(before.py[i]), kTol);
    }
}

TEST(Generic, MovingTheSystemLeavesParticlesInTheWorldUnlessCarried) {
    const CheckedEffect e = wired_effect(EffectClass::Generic, echo_settings(), {});
    System sys(e, 5);
    sys.step_fixed();
    const Snapshot a(sys);
    sys.set_position({1.0f, 2.0f, 3.0f});
    EXPECT_EQ(sys.position(), (Vec3{1.0f, 2.0f, 3.0f}));
    EXPECT_FLOAT_EQ(sys.elements().px[0], a.px[0] - 1.0f);
    EXPECT_FLOAT_EQ(sys.elements().pz[0], a.pz[0] - 3.0f);
    sys.set_position({5.0f, 2.0f, 3.0f}, true);
    EXPECT_FLOAT_EQ(sys.elements().px[0], a.px[0] - 1.0f);
}

TEST(Generic, ABadEffectNeverBecomesACheckedEffectSoNoSystemRunsIt) {
    Effect e = wired_effect(EffectClass::Generic, echo_settings(), {}).edit();
    e.settings.ttl_min = 0.0f;
    std::string why;
    EXPECT_FALSE(CheckedEffect::check(e, &why));
    EXPECT_EQ(why.rfind("settings.ttl_min:", 0), 0u) << why;
    e = wired_effect(EffectClass::Generic, echo_settings(), {}).edit();
    e.cls = EffectClass::Plane;
    EXPECT_FALSE(CheckedEffect::check(e, &why));
    EXPECT_EQ(why.rfind("genome:", 0), 0u) << why;
    EXPECT_THROW((void)CheckedEffect::check_or_throw(e), std::invalid_argument);
}

TEST(Generic, ColumnsDoNotMoveWhileStepping) {
    Rng rng(1);
    CheckedEffect e = neatfx::fixtures::minimal_effect(EffectClass::Generic, rng);
    System sys(e, 6);
    sys.step_fixed();
    const float* px = sys.elements().px.data();
    for (int i = 0; i < 600; ++i) sys.step(1.0 / 60.0);
    EXPECT_EQ(sys.elements().px.data(), px);  // reserved up front: no reallocation
}

}  // namespace
}  // namespace neatfx::fx
